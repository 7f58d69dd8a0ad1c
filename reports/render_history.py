#!/usr/bin/python3
"""Figures of `mpsverify history`: one PNG per metric, its value at each point (oldest first), per code."""
import csv
import re
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out: Path) -> None:
    with open(out / "history.csv", newline="") as f:
        rows = list(csv.reader(f))
    labels = rows[0][3:]
    by_metric = {}
    for name, code, probe, *values in rows[1:]:
        key = name + (f" [{probe}]" if probe else "")
        by_metric.setdefault(key, []).append((code, [float(v) if v else float("nan") for v in values]))
    x = list(range(1, len(labels) + 1))
    for key, lines in by_metric.items():
        fig, ax = plt.subplots(figsize=(6.0, 3.2))
        for code, values in lines:
            ax.plot(x, values, "o-", label=code)
        ax.set_xticks(x)
        ax.set_xlabel("point (oldest first; history.md lists them)")
        ax.set_title(key, fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out / ("history_" + re.sub(r"[^A-Za-z0-9_]+", "_", key).strip("_") + ".png"), dpi=90)
        plt.close(fig)


if __name__ == "__main__":
    main(Path(sys.argv[1]))
