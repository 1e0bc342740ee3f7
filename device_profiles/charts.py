"""PNG charts of a profile report (matplotlib, Agg backend), written atomically."""
from __future__ import annotations

import io
from pathlib import Path

from common.atomic import atomic_write_bytes


def _save(fig, path: Path) -> None:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    atomic_write_bytes(path, buf.getvalue())


def write_charts(report: dict, out_dir: str | Path, top: int = 12) -> list[Path]:
    """latency_by_op.png (per graph, the `top` op types by predicted ms) and budgets.png
    (each verdict's estimate as % of its budget). Returns the paths written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    graphs = report["graphs"]
    fig, axes = plt.subplots(1, len(graphs), figsize=(5 * len(graphs), 4.2))
    for ax, (g, e) in zip(axes, graphs.items()):
        items = list(e["latency_ms_by_op"].items())[:top][::-1]
        ax.barh([k for k, _ in items], [v for _, v in items], color="#4c72b0")
        ax.set_title(f"{g}: {e['latency_ms']:.2f} ms ({e['unit']}, {e['precision']})")
        ax.set_xlabel("predicted latency (ms)")
    fig.suptitle(f"{report['display_name']}: latency by op type")
    paths = [out_dir / "latency_by_op.png"]
    _save(fig, paths[0])
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.5, 3.6))
    names, share, colors = [], [], []
    for v in report["verdicts"]:
        # FPS: budget / achieved so that bars under 100 % pass for every metric
        s = v["budget"] / v["value"] * 100 if v["metric"] == "fps" else v["value"] / v["budget"] * 100
        names.append(f"{v['metric']} ({v['value']:.3g} / {v['budget']:.3g} {v['unit']})")
        share.append(s)
        colors.append("#55a868" if v["status"] == "PASS" else "#c44e52")
    ax.barh(names[::-1], share[::-1], color=colors[::-1])
    ax.axvline(100, color="k", lw=1)
    ax.set_xscale("log")
    ax.set_xlabel("% of budget used (fps: target / achieved); line = budget")
    ax.set_title(f"{report['display_name']}, {report['precision']}")
    paths.append(out_dir / "budgets.png")
    _save(fig, paths[1])
    plt.close(fig)
    return paths
