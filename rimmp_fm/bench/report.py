"""Rendering a suite: rich tables, CSV and a PNG plot (time against size, log scale)."""
from __future__ import annotations

import csv
from typing import Sequence

from .suite import SuiteResult, limit_rows


def cells_table(res: SuiteResult, title: str):
    from rich.table import Table
    t = Table(title=title)
    for col in ("instance", "backend", "variant", "status", "K", "median s", "x best",
                "peak MB", "runs"):
        t.add_column(col, justify="left" if col in ("instance", "backend", "variant", "status")
                     else "right")
    for c in res.cells:
        d = c.as_dict(res.best(c))
        t.add_row(c.instance, c.backend, c.variant, c.status, str(d["k"]), d["median_s"],
                  d["ratio_to_best"], d["peak_mb"], str(d["runs"]))
    return t


def limits_table(res: SuiteResult, title: str):
    from rich.table import Table
    t = Table(title=title)
    for col in ("instance", "figure", "value"):
        t.add_column(col, justify="right" if col == "value" else "left")
    for row in limit_rows(res):
        t.add_row(*row)
    return t


def write_csv(res: SuiteResult, path: str) -> None:
    """The cells, then the limit figures (``kind = limit``), in one CSV file."""
    cols = list(res.cells[0].as_dict()) if res.cells else ["instance"]
    cols += ["figure", "value"]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, restval="")
        w.writeheader()
        for c in res.cells:
            w.writerow(c.as_dict(res.best(c)))
        for inst, fig, val in limit_rows(res):
            w.writerow({"instance": inst, "kind": "limit", "figure": fig, "value": val})


def plot(res: SuiteResult, path: str) -> None:
    """Median seconds against instance size, one panel per family, one line per
    backend/variant, log scale."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    families: list[str] = []
    for c in res.cells:
        if c.family not in families:
            families.append(c.family)
    fig, axes = plt.subplots(1, max(1, len(families)), figsize=(4 * max(1, len(families)), 3.5),
                             squeeze=False)
    for ax, fam in zip(axes[0], families):
        lines: dict[str, list[tuple[int, float]]] = {}
        for c in res.cells:
            if c.family == fam and c.median:
                lines.setdefault(f"{c.backend}/{c.variant}", []).append((c.size, c.median))
        for label, pts in sorted(lines.items()):
            pts.sort()
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=label)
        ax.set_yscale("log")
        ax.set_title(fam)
        ax.set_xlabel("size")
        ax.set_ylabel("median wall s")
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fresh_rule(instances: Sequence, suite: str) -> dict:
    """Which cells the quick suite leaves out, to stay near two minutes on two busy
    cores: the fresh variant (re-encoding per K) of the larger zigzags runs on z3 only
    (it is the baseline of figure (c)), and cvc5, whose incremental deepening takes
    minutes at 24 walls, skips them (``--suite full`` runs every cell).
    Returns instance name -> (backends, fresh backends)."""
    if suite != "quick":
        return {}
    out = {}
    for i in instances:
        if i.family == "zigzag" and i.size >= 24:
            out[i.name] = (("z3", "yices"), ("z3",))
        elif i.family == "zigzag" and i.size >= 12:
            out[i.name] = (None, ("z3",))
    return out
