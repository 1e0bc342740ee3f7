"""PNG charts of a profile report (matplotlib, Agg backend), written atomically."""
from __future__ import annotations

from pathlib import Path

from common.atomic import atomic_save_figure


def write_charts(report: dict, out_dir: str | Path, top: int = 12) -> list[Path]:
    """latency_by_op.png (per graph, the `top` op types by predicted ms) and budgets.png
    (each verdict's estimate as % of its budget, its error band as whiskers,
    PASS green, MARGINAL orange, FAIL red). Returns the paths written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    graphs = report["graphs"]
    fig, axes = plt.subplots(1, len(graphs), figsize=(5 * len(graphs), 4.2), squeeze=False)
    for ax, (g, e) in zip(axes[0], graphs.items()):
        items = list(e["latency_ms_by_op"].items())[:top][::-1]
        ax.barh([k for k, _ in items], [v for _, v in items], color="#4c72b0")
        ax.set_title(f"{g}: {e['latency_ms']:.2f} ms ({e['unit']}, {e['precision']})")
        ax.set_xlabel("predicted latency (ms)")
    fig.suptitle(f"{report['display_name']}: latency by op type")
    paths = [out_dir / "latency_by_op.png"]
    atomic_save_figure(fig, paths[0], dpi=110)

    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    names, share, colors, lo_err, hi_err = [], [], [], [], []
    colour = {"PASS": "#55a868", "FAIL": "#c44e52", "MARGINAL": "#dd8452"}
    for v in report["verdicts"]:
        # FPS: budget / achieved so that bars under 100 % pass for every metric
        if v["metric"] == "fps":
            s, lo, hi = (v["budget"] / x * 100 for x in (v["value"], v["band"][1], v["band"][0]))
        else:
            s, lo, hi = (x / v["budget"] * 100 for x in (v["value"], v["band"][0], v["band"][1]))
        band = "" if v["band"][0] == v["band"][1] else f", band {v['band'][0]:.3g}-{v['band'][1]:.3g}"
        names.append(f"{v['metric']} ({v['value']:.3g} / {v['budget']:.3g} {v['unit']}{band}) {v['status']}")
        share.append(s)
        lo_err.append(s - lo)
        hi_err.append(hi - s)
        colors.append(colour.get(v["status"], "#888888"))
    ax.barh(names[::-1], share[::-1], color=colors[::-1], xerr=[lo_err[::-1], hi_err[::-1]], capsize=4,
            error_kw={"ecolor": "k", "lw": 1})
    ax.axvline(100, color="k", lw=1)
    ax.set_xscale("log")
    ax.set_xlabel("% of budget used (fps: target / achieved); line = budget; whiskers = error band")
    ax.set_title(f"{report['display_name']}, {report['precision']}")
    paths.append(out_dir / "budgets.png")
    atomic_save_figure(fig, paths[1], dpi=110)
    return paths
