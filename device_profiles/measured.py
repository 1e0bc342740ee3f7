"""The measurements database: published (and users' own) on-device latencies with provenance.

Files (device_profiles/measurements/*.csv, or any path given to `fit --measurements`):

CSV, one measurement a row, header line first (columns in any order; empty cells allowed
where marked optional):

| column | meaning |
|---|---|
| `model` | a zoo model name (`device_profiles.zoo.MODELS`) or any label when `onnx` is given |
| `onnx` | optional: path of the ONNX graph that ran (relative to the CSV file); else the zoo graph of `model` |
| `input` | optional: `name=value,...` bindings of symbolic dims, or a square image size for a zoo model (e.g. `224`) |
| `device` | the device as the source names it (`QCS8450 (Proxy)`) |
| `chipset` | optional: the chip (`qcs8450`) |
| `profile` | the project profile these figures are for (`xr2_gen2`), empty: none yet |
| `unit` | `cpu`, `gpu`, `npu` (or a unit name of the profile, e.g. `cpu_2t`) |
| `runtime` | the runtime (`qnn_dlc`, `tflite`, `onnx`, `ncnn`, `onnxruntime`, ...) |
| `published_precision` | the precision as published (`float`, `w8a8`, `w8a16`, `fp16-arith`, ...) |
| `precision` | what the profiler models: `fp32`, `fp16`, `int8`; empty: not modelled (kept as data, not fitted) |
| `latency_ms` | one inference, ms |
| `statistic` | what the figure is (`published inference_time`, `avg of 10`, `median of 50`, ...) |
| `threads` | optional: CPU threads |
| `power_w`, `energy_mj` | optional: measured power during inference (W) or energy per inference (mJ) |
| `source_repo`, `source_commit`, `source_date`, `source_path` | where the figure was published |
| `notes` | optional |

JSON: a list of such rows, or {"measurements": [rows]}.

ONNX Runtime profiling JSON (the trace `SessionOptions.enable_profiling` writes on a device):
latency = the median `model_run` event duration; the graph, device and precision come from
the caller (`fit --ort-onnx MODEL.onnx --ort-profile NAME --ort-unit cpu`).
"""
from __future__ import annotations

import csv
import json
import statistics
from dataclasses import asdict, dataclass, field
from pathlib import Path

DB_DIR = Path(__file__).with_name("measurements")
FIELDS = ("model", "onnx", "input", "device", "chipset", "profile", "unit", "runtime", "published_precision",
          "precision", "latency_ms", "statistic", "threads", "power_w", "energy_mj", "source_repo", "source_commit",
          "source_date", "source_path", "notes")
REQUIRED = ("model", "device", "unit", "runtime", "latency_ms", "source_repo", "source_path")
MODELLED = ("fp32", "fp16", "int8")


class MeasurementError(ValueError):
    """A measurement file that cannot be read; the message names the file and the row."""


@dataclass
class Measurement:
    model: str
    device: str
    unit: str
    runtime: str
    latency_ms: float
    source_repo: str
    source_path: str
    precision: str = ""
    published_precision: str = ""
    onnx: str = ""
    input: str = ""
    chipset: str = ""
    profile: str = ""
    statistic: str = ""
    threads: str = ""
    power_w: float | None = None
    energy_mj: float | None = None
    source_commit: str = ""
    source_date: str = ""
    notes: str = ""
    file: str = field(default="", compare=False)   # the database file it came from
    row: int = field(default=0, compare=False)

    @property
    def key(self) -> str:
        """The model identity for held-out splits: a whole model, all its precisions."""
        return self.model

    def source(self) -> str:
        at = f"@{self.source_commit[:12]}" if self.source_commit else ""
        when = f" ({self.source_date})" if self.source_date else ""
        return f"{self.source_repo}{at}:{self.source_path}{when}"

    def as_row(self) -> dict:
        d = asdict(self)
        return {k: ("" if d[k] is None else d[k]) for k in FIELDS}


def _number(v, where, name, optional=False):
    if v in (None, "") and optional:
        return None
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise MeasurementError(f"{where}: {name}: expected a number, got {v!r}") from None
    if not x > 0:
        raise MeasurementError(f"{where}: {name}: must be > 0, got {v!r}")
    return x


def from_row(d: dict, file: str = "", row: int = 0) -> Measurement:
    where = f"{file}:{row}" if row else file or "<measurement>"
    for k in REQUIRED:
        if d.get(k) in (None, ""):
            raise MeasurementError(f"{where}: {k}: missing required field")
    prec = (d.get("precision") or "").strip()
    if prec and prec not in MODELLED:
        raise MeasurementError(f"{where}: precision: '{prec}' is not one of {', '.join(MODELLED)} (leave it empty "
                               "for a precision the profiler does not model)")
    kw = {k: str(d.get(k) or "").strip() for k in FIELDS if k not in ("latency_ms", "power_w", "energy_mj")}
    return Measurement(**kw, latency_ms=_number(d["latency_ms"], where, "latency_ms"),
                       power_w=_number(d.get("power_w"), where, "power_w", True),
                       energy_mj=_number(d.get("energy_mj"), where, "energy_mj", True), file=file, row=row)


def read_csv(path: str | Path) -> list[Measurement]:
    path = Path(path)
    with open(path, newline="") as f:
        lines = [ln for ln in f if ln.strip() and not ln.startswith("#")]
    reader = csv.DictReader(lines)
    if reader.fieldnames is None or "latency_ms" not in reader.fieldnames:
        raise MeasurementError(f"{path}: not a measurements CSV (no header with latency_ms; see "
                               "device_profiles/measured.py for the columns)")
    unknown = set(reader.fieldnames) - set(FIELDS)
    if unknown:
        raise MeasurementError(f"{path}: unknown column '{min(unknown)}' (columns: {', '.join(FIELDS)})")
    return [from_row(d, str(path), k) for k, d in enumerate(reader, 2)]


def is_ort_profile(data) -> bool:
    return isinstance(data, list) and any(isinstance(e, dict) and e.get("name") == "model_run" for e in data)


def ort_profile_latency_ms(data: list, skip: int = 1) -> tuple[float, int]:
    """(median model_run duration in ms, runs used) of an ONNX Runtime profiling trace; the
    first `skip` runs (warm-up) are left out when more remain."""
    runs = [e["dur"] for e in data if isinstance(e, dict) and e.get("name") == "model_run" and "dur" in e]
    if not runs:
        raise MeasurementError("no model_run events")
    if len(runs) > skip:
        runs = runs[skip:]
    return statistics.median(runs) / 1e3, len(runs)


def read_ort_profile(path: str | Path, onnx_path: str | Path, device: str, unit: str, precision: str,
                     profile: str = "", runtime: str = "onnxruntime") -> list[Measurement]:
    """One measurement from an ONNX Runtime profiling JSON taken on the device."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise MeasurementError(f"{path}: not JSON: {err}") from None
    if not is_ort_profile(data):
        raise MeasurementError(f"{path}: not an ONNX Runtime profiling trace (no model_run events)")
    ms, runs = ort_profile_latency_ms(data)
    onnx_path = Path(onnx_path)
    return [from_row({"model": onnx_path.stem, "onnx": str(onnx_path.resolve()), "device": device, "profile": profile,
                      "unit": unit, "runtime": runtime, "precision": precision, "published_precision": precision,
                      "latency_ms": ms, "statistic": f"median model_run of {runs} (ORT profile)",
                      "source_repo": "local", "source_path": str(path)}, str(path))]


def read(path: str | Path) -> list[Measurement]:
    """Measurements of a CSV or JSON file (see the module doc)."""
    path = Path(path)
    if not path.exists():
        raise MeasurementError(f"{path}: no such measurements file")
    if path.suffix.lower() == ".csv":
        return read_csv(path)
    try:
        data = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise MeasurementError(f"{path}: neither a measurements CSV nor JSON: {err}") from None
    if is_ort_profile(data):
        raise MeasurementError(f"{path}: an ONNX Runtime profiling trace: pass it with --ort-onnx MODEL.onnx "
                               "(the graph that ran), --ort-profile and --ort-unit")
    rows = data.get("measurements") if isinstance(data, dict) else data
    if not isinstance(rows, list):
        raise MeasurementError(f"{path}: expected a list of measurements or {{\"measurements\": [...]}}")
    return [from_row(d, str(path), k) for k, d in enumerate(rows, 1)]


def database(paths=None) -> list[Measurement]:
    """Every measurement of the given files (default: every CSV under measurements/)."""
    paths = paths or sorted(DB_DIR.glob("*.csv"))
    out = []
    for p in paths:
        out += read(p)
    return out


def write_csv(path: str | Path, rows: list[Measurement], header: str = "") -> None:
    import io

    from common.atomic import atomic_write_text

    buf = io.StringIO()
    for line in header.splitlines():
        buf.write(f"# {line}\n")
    w = csv.DictWriter(buf, FIELDS, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow(r.as_row())
    atomic_write_text(path, buf.getvalue())


# --- importers: published figures into rows ---------------------------------------------------
AIHUB_REPO = "github.com/quic/ai-hub-models"


def aihub_rows(perf: dict, model: str, commit: str, date: str, path: str, devices: dict[str, tuple[str, str]],
               components: dict[str, str] | None = None) -> list[Measurement]:
    """Rows of one Qualcomm AI Hub `perf.yaml` mapping (precisions -> components ->
    performance_metrics -> device -> runtime). devices: published device name -> (chipset,
    project profile or ''). components: component name -> model label (default: the model
    for a single component). Float on the NPU is modelled as fp16 (the HTP runs float graphs
    in half precision), float on the CPU as fp32, w8a8 as int8; w8a16 and others are kept
    with an empty `precision`."""
    rows = []
    for pub_prec, pd in (perf.get("precisions") or {}).items():
        comps = pd.get("components") or {}
        for comp, cd in comps.items():
            label = (components or {}).get(comp, model if len(comps) == 1 else f"{model}:{comp}")
            for dev, by_rt in (cd.get("performance_metrics") or {}).items():
                if dev not in devices:
                    continue
                chip, prof = devices[dev]
                for rt, m in (by_rt or {}).items():
                    if not isinstance(m, dict) or m.get("job_status") != "Passed" or not m.get("inference_time_milliseconds"):
                        continue
                    unit = str(m.get("primary_compute_unit", "")).lower()
                    prec = {"float": "fp16" if unit == "npu" else "fp32" if unit == "cpu" else "",
                            "w8a8": "int8"}.get(pub_prec, "")
                    lc = m.get("layer_counts") or {}
                    rows.append(Measurement(
                        model=label, device=dev, unit=unit, runtime=rt, latency_ms=float(m["inference_time_milliseconds"]),
                        source_repo=AIHUB_REPO, source_path=path, precision=prec, published_precision=pub_prec,
                        chipset=chip, profile=prof, statistic="published inference_time_milliseconds",
                        source_commit=commit, source_date=date,
                        notes=f"job {m.get('job_id', '?')}; layers {lc.get('total', '?')} total, "
                              f"{lc.get(unit, lc.get('npu', '?'))} on {unit}"))
    return rows


def ncnn_bench_rows(text: str, section: str, commit: str, date: str, device: str, chipset: str, profile: str,
                    unit: str, models: dict[str, str], threads: int, gpu: bool = False) -> list[Measurement]:
    """Rows of one `benchncnn` run printed in Tencent/ncnn benchmark/README.md: `section` is
    the heading line, the run is the block whose `num_threads` is `threads` and whose
    gpu_device is >= 0 (gpu) or -1. models: benchncnn name -> zoo model (or label); the
    `_int8` variants are measured with int8 arithmetic, the rest with ncnn's default fp16
    storage and arithmetic (benchncnn turns both on). The figure is the run's min (a loop
    disturbed by another process shows in max and avg, e.g. 9.0 / 72.98 / 33.88 ms); min,
    avg and max are kept in `notes`."""
    lines = text.splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.strip().startswith("#") and section in ln)
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("### ")), len(lines))
    block, rows, cur = lines[start:end], [], None
    for ln in block:
        s = ln.strip()
        if s.startswith("num_threads"):
            cur = {"threads": int(s.split("=")[1])}
        elif s.startswith("gpu_device") and cur is not None:
            cur["gpu"] = int(s.split("=")[1]) >= 0
        elif "avg =" in s and cur is not None and cur.get("threads") == threads and cur.get("gpu", False) == gpu:
            name = s.split()[0]
            base = name.removesuffix("_int8")
            if base not in models:
                continue
            best = float(s.split("min =")[1].split()[0])
            avg = float(s.split("avg =")[1].split()[0])
            worst = float(s.split("max =")[1].split()[0])
            int8 = name.endswith("_int8")
            rows.append(Measurement(
                model=models[base], device=device, unit=unit, runtime="ncnn" + (" vulkan" if gpu else ""),
                latency_ms=best, source_repo="github.com/Tencent/ncnn", source_path="benchmark/README.md",
                precision="int8" if int8 else "fp16", published_precision=name, chipset=chipset, profile=profile,
                statistic="benchncnn min of the loops (robust to a disturbed loop)", threads=str(threads),
                source_commit=commit, source_date=date,
                notes=f"section '{section}'; min {best} / avg {avg} / max {worst} ms"))
    return rows
