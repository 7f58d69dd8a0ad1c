#!/usr/bin/python3
"""Renders the sand-water run-up study: figures like the source study's and study.md / study.html.

  render_sand_study.py --scene SCENE --study DIR --out DIR

Input (written by scripts/sand_study.sh): DIR/mps/results.csv (the density-only sweep), DIR/mps_grain/results.csv
(the same with the grain-size effect sand_drift, sand carried as a grain
volume fraction, optional), DIR/foam/results.csv (interFoam, pure water, optional), the runs'
series.csv and snapshots, DIR/timings.txt. The overflow q and its sand part are the comparator's (compare/,
written into every series.csv); this script only divides and plots them:
  q0 = the initial column volume per unit width (column.width * H), gamma' = overflow_sand_volume / overflow_volume.
Needs Debian's python3-matplotlib, python3-numpy and python3-meshio (run with /usr/bin/python3).
"""
import argparse
import base64
import csv
import html
import json
import math
import os
import re
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402

WATER = "#1f77b4"
SAND = "#8c564b"
FRACTION_MAP = matplotlib.colors.LinearSegmentedColormap.from_list("water_sand", [WATER, SAND])
RHO_WATER, RHO_SAND = 1000.0, 2650.0  # replaced by the scene's densities in main()
H_COLOURS = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02"]


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def read_series(path):
    with open(path) as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return {name: np.array([float(r[k]) for r in rows[1:]]) for k, name in enumerate(rows[0])}


def run_name(row, keys):
    # The sweep names a run by the last component of each varied key (app/cmd_sweep.cpp).
    return "_".join("%s=%s" % (k.split(".")[-1], row[k]) for k in keys)


def failure_of(sweep_dir, name):
    """(reason, time of failure or None) of a run that did not complete: the solver's own words from run.json
    (MPS: 'failure', the step, particle and speed) or else the last error line of the sweep's log (interFoam, a
    run stopped by a signal, a run that never started)."""
    run_json = os.path.join(sweep_dir, "runs", name, "run.json")
    if os.path.exists(run_json):
        try:
            with open(run_json) as f:
                run = json.load(f)
            if run.get("failure"):
                return "%s: %s" % (run.get("status", "failed"), run["failure"]), run.get("end_time")
        except (OSError, ValueError):
            pass
    log = os.path.join(sweep_dir, "logs", name + ".log")
    if os.path.exists(log):
        lines = [line.strip() for line in open(log, errors="replace") if line.strip()]
        errors = [line for line in lines if line.lower().startswith("error") or "[error]" in line]
        if errors or lines:
            return (errors or lines)[-1][:400], None
        return "the log %s is empty (the run did not start or was killed at once)" % log, None
    return "no run.json and no log: the run was never started (interrupted sweep?)", None


def load_sweep(sweep_dir, width):
    """{(H, gamma): record} from a sweep's results.csv; None when the sweep is absent."""
    path = os.path.join(sweep_dir, "results.csv")
    if not os.path.exists(path):
        return None
    rows = read_rows(path)
    # The wall times are in costs.csv, row for row (results.csv holds only what the runs computed).
    costs_path = os.path.join(sweep_dir, "costs.csv")
    costs = read_rows(costs_path) if os.path.exists(costs_path) else [{} for _ in rows]
    keys = [k for k in rows[0].keys() if k.startswith("column.")] if rows else []
    out = {}
    for r, cost in zip(rows, costs):
        h = float(r["column.height"])
        g = float(r.get("column.sand_fraction", "0") or 0)
        name = run_name(r, keys)
        rec = {"status": r["status"], "dir": os.path.join(sweep_dir, "runs", name), "H": h, "gamma": g,
               "q0": width * h}
        if r["status"] != "completed":
            rec["reason"], rec["failed_at"] = failure_of(sweep_dir, name)
        if r["status"] == "completed":
            q, qs = float(r["overflow_volume"]), float(r["overflow_sand_volume"])
            v0, v1 = float(r["initial_fluid_volume"]), float(r["fluid_volume"])
            rec.update(q=q, q_sand=qs, q0=width * h, q_rel=q / (width * h),
                       gamma_prime=qs / q if q > 0 else float("nan"), balance=abs(v1 - v0) / v0,
                       lost=float(r["lost"] or 0), wall=float(cost.get("wall_seconds") or "nan"), elements=int(r["elements"]),
                       steps=int(r["steps"]))
        out[(h, g)] = rec
    return out


def resolution_of(sweep, key):
    """The resolution the sweep's runs report in run.json (l0 for MPS, cell for interFoam), e.g. "5 mm"."""
    values = set()
    for rec in (sweep or {}).values():
        path = os.path.join(rec["dir"], "run.json")
        try:
            with open(path) as f:
                v = json.load(f).get(key)
            if v:
                values.add("%g mm" % (1000 * v))
        except (OSError, ValueError):
            pass
    return " and ".join(sorted(values)) if values else "unknown resolution"


def completed(sweep):
    return {k: v for k, v in (sweep or {}).items() if v["status"] == "completed"}


def heights_of(sweep):
    return sorted({k[0] for k in sweep})


def gammas_of(sweep, h):
    return sorted(g for (hh, g) in sweep if hh == h)


def finish(fig, ax, title, path, legend=True):
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(fontsize=8)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def figure_snapshots(sweep_all, h, gammas, times, path, label):
    """Snapshots of the runs (H, gamma) for gamma in gammas; a run that failed shows its snapshots up to the
    failure and, after it, a panel that says when and why it failed. False when a run or every snapshot is absent."""
    runs = [sweep_all.get((h, g)) for g in gammas]
    if any(r is None for r in runs):
        return False
    walls_files = [os.path.join(r["dir"], "snapshots", "walls.vtu") for r in runs]
    walls_files = [f for f in walls_files if os.path.exists(f)]
    if not walls_files:
        return False
    walls = meshio.read(walls_files[0])
    fig, axes = plt.subplots(len(times), len(gammas), figsize=(6.2 * len(gammas), 1.55 * len(times)), squeeze=False)
    for col, (g, run) in enumerate(zip(gammas, runs)):
        pvd_path = os.path.join(run["dir"], "particles.pvd")
        pvd = open(pvd_path).read() if os.path.exists(pvd_path) else ""
        snaps = [(float(t), f) for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd)]
        failed = run["status"] != "completed"
        for row, t in enumerate(times):
            ax = axes[row][col]
            ax.set_xlim(-0.02, 1.52)
            ax.set_ylim(-0.22, 0.25)
            ax.set_aspect("equal")
            ax.tick_params(labelsize=6)
            ax.scatter(walls.points[:, 0], walls.points[:, 1], c="0.6", s=0.3, linewidths=0)
            last = max((ts for ts, _ in snaps), default=None)
            if failed and (last is None or t > last + 0.05):
                ax.text(0.75, 0.02, "run FAILED%s:\n%s" % (
                    " at t = %.3f s" % run["failed_at"] if run.get("failed_at") is not None else "",
                    "\n".join(wrap_text(run.get("reason", ""), 110)[:3])),
                        ha="center", va="center", fontsize=5.5, color="red")
                ax.set_title("gamma = %.1f, t = %.2f s: no state (failed)" % (g, t), fontsize=8, color="red")
                continue
            ts, f = min(snaps, key=lambda s: abs(s[0] - t))
            m = meshio.read(os.path.join(run["dir"], f))
            sand = m.point_data["material"].astype(int) == 1
            fluid = m.point_data["kind"].astype(int) == 0
            rho = m.point_data["density"]
            if not sand.any() and fluid.any() and rho[fluid].max() > rho[fluid].min():
                # Sand carried as a grain fraction (sand_drift): colour each particle by its fraction.
                share = np.clip((rho - RHO_WATER) / (RHO_SAND - RHO_WATER), 0.0, 1.0)
                ax.scatter(m.points[fluid, 0], m.points[fluid, 1], c=share[fluid], cmap=FRACTION_MAP, vmin=0.0,
                           vmax=1.0, s=0.5, linewidths=0)
            else:
                ax.scatter(m.points[~sand, 0], m.points[~sand, 1], c=WATER, s=0.5, linewidths=0)
                ax.scatter(m.points[sand, 0], m.points[sand, 1], c=SAND, s=1.2, linewidths=0)
            ax.set_title("gamma = %.1f, t = %.2f s%s" % (g, ts, " (run failed later)" if failed else ""), fontsize=8)
    fig.suptitle("%s, H = %.2f m: water (blue), sand (brown), walls (grey)" % (label, h), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return True


def wrap_text(text, width):
    words, lines, line = text.split(), [], ""
    for w in words:
        if line and len(line) + 1 + len(w) > width:
            lines.append(line)
            line = w
        else:
            line = (line + " " + w).strip()
    return lines + ([line] if line else [])


def mark_failed(ax, failed, colour_of, label):
    """Failed runs as red-edged crosses on the gamma axis (they have no final q), one legend entry per H."""
    for h in sorted({k[0] for k in failed}):
        gs = sorted(g for (hh, g) in failed if hh == h)
        ax.plot(gs, [0.0] * len(gs), "x", ms=10, mew=2.2, color=colour_of(h), clip_on=False, zorder=5,
                label="%s H = %.2f m FAILED (no q)" % (label, h))


def failed_of(sweep_all):
    return {k: v for k, v in (sweep_all or {}).items() if v["status"] != "completed"}


def colour_function(heights):
    hs = sorted(heights)
    return lambda h: H_COLOURS[hs.index(h) % len(H_COLOURS)] if h in hs else "k"


def figure_q(mps, grain, foam, mixture, failed, path):
    """failed: {label: {(H, gamma): record}} of the runs that did not complete."""
    fig, ax = plt.subplots(figsize=(7.0, 5.8))
    all_h = sorted(set(heights_of(mps)) | {k[0] for f in failed.values() for k in f} | {k[0] for k in foam}
                   | {k[0] for k in mixture})
    colour_of = colour_function(all_h)
    for label, recs in failed.items():
        mark_failed(ax, recs, colour_of, label)
    for h in all_h:
        c = colour_of(h)
        gs = gammas_of(mps, h)
        if gs:
            ax.plot(gs, [mps[(h, g)]["q_rel"] for g in gs], "o-", color=c, label="MPS H = %.2f m" % h)
        if grain:
            gd = gammas_of(grain, h)
            if gd:
                ax.plot(gd, [grain[(h, g)]["q_rel"] for g in gd], "s--", mfc="none", color=c,
                        label="MPS + sand_drift H = %.2f m" % h)
        if foam and (h, 0.0) in foam:
            ax.axhline(foam[(h, 0.0)]["q_rel"], color=c, ls=":", lw=1.5)
            ax.plot([0.0], [foam[(h, 0.0)]["q_rel"]], "*", ms=11, color=c,
                    label="interFoam pure water H = %.2f m" % h)
        gm = sorted(g for (hh, g) in mixture if hh == h)
        if gm:
            ax.plot(gm, [mixture[(h, g)]["q_rel"] for g in gm], "^", ms=9, mfc="none", color=c,
                    label="interFoam mixture H = %.2f m" % h)
    ax.set_xlabel("sand fraction of the column gamma")
    ax.set_ylabel("overflow q / q0 (q0 = column volume)")
    ax.set_ylim(bottom=0.0)
    fig.legend(fontsize=7, loc="lower center", ncol=3)
    fig.subplots_adjust(bottom=0.32)
    ax.grid(alpha=0.3)
    ax.set_title("Fig. 4: overflow into the reservoir against the column's sand fraction", fontsize=10)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def figure_gamma_prime(mps, grain, failed, path):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.plot([0, 0.5], [0, 0.5], color="0.5", lw=0.8, label="gamma' = gamma")
    all_h = sorted(set(heights_of(mps)) | {k[0] for f in failed.values() for k in f})
    colour_of = colour_function(all_h)
    for label, recs in failed.items():
        mark_failed(ax, {k: v for k, v in recs.items() if k[1] > 0}, colour_of, label)
    for h in heights_of(mps):
        c = colour_of(h)
        gs = gammas_of(mps, h)
        ax.plot(gs, [mps[(h, g)]["gamma_prime"] for g in gs], "o-", color=c, label="MPS H = %.2f m" % h)
        if grain:
            gd = gammas_of(grain, h)
            if gd:
                ax.plot(gd, [grain[(h, g)]["gamma_prime"] for g in gd], "s--", mfc="none", color=c,
                        label="+ sand_drift H = %.2f m" % h)
    ax.set_xlabel("sand fraction of the column gamma")
    ax.set_ylabel("sand fraction of the overflow gamma'")
    finish(fig, ax, "Fig. 5: sand fraction of the overflow against that of the column", path)


def figure_history(sweep_all, h, path):
    """q(t)/q0 of every run at H; a failed run's partial series ends in a cross at its failure."""
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for g in gammas_of(sweep_all, h):
        rec = sweep_all[(h, g)]
        series = os.path.join(rec["dir"], "series.csv")
        if not os.path.exists(series):
            continue
        s = read_series(series)
        if not len(s.get("t", [])):
            continue
        q = s["overflow_volume"] / rec["q0"]
        if rec["status"] == "completed":
            ax.plot(s["t"], q, label="gamma = %.1f" % g)
        else:
            line, = ax.plot(s["t"], q, "--", label="gamma = %.1f FAILED at t = %.2f s" % (g, s["t"][-1]))
            ax.plot([s["t"][-1]], [q[-1]], "x", ms=9, mew=2, color=line.get_color())
    ax.set_xlabel("t [s]")
    ax.set_ylabel("q(t) / q0")
    finish(fig, ax, "Overflow history, MPS, H = %.2f m (the final value is q)" % h, path)


def spread(values):
    v = np.array(values)
    return (v.max() - v.min()) / v.mean()


def slope(xs, ys):
    return float(np.polyfit(np.array(xs), np.array(ys), 1)[0])


def sweep_findings(mps, gammas, excluded):
    """The findings on q and gamma' from the completed runs `mps`; `excluded` notes the runs left out."""
    find = []
    hs = heights_of(mps)
    q_by_h = {h: [mps[(h, g)]["q_rel"] for g in gammas_of(mps, h)] for h in hs}
    spreads = {h: spread(q_by_h[h]) for h in hs}
    slopes = {h: slope(gammas_of(mps, h), q_by_h[h]) for h in hs if len(q_by_h[h]) > 1}  # a trend needs two runs
    mean_q = {h: float(np.mean(q_by_h[h])) for h in hs}
    grows_with_h = all(mean_q[hs[k + 1]] > mean_q[hs[k]] for k in range(len(hs) - 1))
    find.append("**q against gamma.** Over gamma = %s the spread (max - min) / mean of q/q0 is %s. The fitted "
                "slope d(q/q0)/d(gamma) is %s. Source study: q \"nearly uniform irrespective of the sand fraction\"."
                % (", ".join("%.1f" % g for g in gammas),
                   ", ".join("%.1f %% at H = %.2f m (%d runs)" % (100 * spreads[h], h, len(q_by_h[h])) for h in hs),
                   ", ".join("%+.3f at H = %.2f m" % (slopes[h], h) for h in slopes)))
    find.append("**q against H.** Mean q/q0 over gamma: %s; %s with H (source study: q grows with H; in "
                "absolute terms q = %s m2/m at gamma = 0)."
                % (", ".join("%.4f at H = %.2f m" % (mean_q[h], h) for h in hs),
                   "it grows monotonically" if grows_with_h else "it does NOT grow monotonically",
                   ", ".join("%.5f" % mps[(h, 0.0)]["q"] for h in hs if (h, 0.0) in mps)))
    mono = {}
    for h in hs:
        gs = [g for g in gammas_of(mps, h) if g > 0]
        if len(gs) < 2:
            continue  # one sand fraction says nothing about a trend
        gp = [mps[(h, g)]["gamma_prime"] for g in gs]
        mono[h] = all(gp[k + 1] > gp[k] for k in range(len(gp) - 1))
    ratio = {h: [mps[(h, g)]["gamma_prime"] / g for g in gammas_of(mps, h) if g > 0] for h in hs}
    ratio = {h: v for h, v in ratio.items() if v}
    find.append("**gamma' against gamma.** gamma' grows monotonically with gamma at %s of %d heights (%s); "
                "gamma'/gamma ranges over %s. Source study: gamma' increases with gamma, monotonically, roughly in "
                "proportion, whatever the column."
                % (sum(mono.values()), len(mono),
                   ", ".join("H = %.2f m: %s" % (h, "yes" if mono[h] else "NO") for h in mono),
                   ", ".join("%.2f .. %.2f at H = %.2f m" % (min(ratio[h]), max(ratio[h]), h) for h in ratio)))
    if excluded:
        find = [f + excluded for f in find]
    return find


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scene", required=True)
    ap.add_argument("--study", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    global RHO_WATER, RHO_SAND
    with open(a.scene, "rb") as f:
        scene = tomllib.load(f)
    width = scene["column"]["width"]
    RHO_WATER = scene["materials"]["water"]["density"]
    RHO_SAND = scene["materials"].get("sand", {}).get("density", RHO_SAND)
    mps_all = load_sweep(os.path.join(a.study, "mps"), width)
    if mps_all is None:
        raise SystemExit("no MPS sweep in %s/mps" % a.study)
    grain_all = load_sweep(os.path.join(a.study, "mps_grain"), width)
    foam_all = load_sweep(os.path.join(a.study, "foam"), width)
    mixture_all = {}
    mixture_root = os.path.join(a.study, "foam_mixture")
    if os.path.isdir(mixture_root):
        for name in sorted(os.listdir(mixture_root)):
            if name.startswith("gamma="):
                g = float(name.split("=")[1])
                for (h, _), rec in (load_sweep(os.path.join(mixture_root, name), width) or {}).items():
                    rec["gamma"] = g
                    mixture_all[(h, g)] = rec
    mps, grain, foam = completed(mps_all), completed(grain_all), completed(foam_all)
    mixture = completed(mixture_all)
    # Every run that did not complete, by part of the study, with the solver's reason: in the tables (their
    # cells say "failed"), in the figures (crosses on the gamma axis) and in a table of their own.
    failed_parts = {"MPS": failed_of(mps_all), "MPS + sand_drift": failed_of(grain_all),
                    "interFoam": failed_of(foam_all), "interFoam mixture": failed_of(mixture_all)}
    failed_parts = {k: v for k, v in failed_parts.items() if v}
    failed_mark = " (failed runs: crosses on the gamma axis, see 'Failed runs')" if failed_parts else ""
    hs = heights_of(mps)
    figures = []
    if figure_snapshots(mps_all, 0.10, [0.0, 0.3], [0.3, 0.6, 0.9, 1.2, 2.0, 4.0],
                        os.path.join(a.out, "fig3_snapshots.png"), "Fig. 3: run-up, MPS (density only)"):
        figures.append(("fig3_snapshots.png", "Fig. 3: run-up at gamma = 0 and 0.3 (H = 0.10 m, MPS, density only)"))
    if grain_all and figure_snapshots({**mps_all, **grain_all}, 0.10, [0.3], [0.3, 0.6, 0.9, 1.2, 2.0, 4.0],
                                     os.path.join(a.out, "fig3b_snapshots_grain.png"), "MPS + sand_drift"):
        figures.append(("fig3b_snapshots_grain.png", "The same at gamma = 0.3 with the grain-size effect sand_drift "
                        "(every particle carries sand as a grain fraction, colour from water to sand by its fraction)"))
    figure_q(mps, grain, foam, mixture, {k: v for k, v in failed_parts.items() if k != "interFoam mixture"},
             os.path.join(a.out, "fig4_q_vs_gamma.png"))
    figures.append(("fig4_q_vs_gamma.png", "Fig. 4: q/q0 against gamma for each H; interFoam pure water (stars, dotted) "
                    "and homogeneous mixture (triangles)" + failed_mark))
    figure_gamma_prime(mps, grain, {k: v for k, v in failed_parts.items() if k.startswith("MPS")},
                       os.path.join(a.out, "fig5_gamma_prime.png"))
    figures.append(("fig5_gamma_prime.png", "Fig. 5: gamma' against gamma for each H" + failed_mark))
    if any(k[0] == 0.10 for k in mps_all):
        figure_history(mps_all, 0.10, os.path.join(a.out, "overflow_history.png"))
        figures.append(("overflow_history.png", "Overflow q(t)/q0 at H = 0.10 m: settled before t = 4 s? (a failed "
                        "run dashed, to its failure)"))

    # Findings, every number from the tables above.
    find = []
    q_table, gp_table = [], []
    gammas = sorted({g for (_, g) in mps_all})
    def cell(h, g, key, form):  # a run that did not complete shows its status
        if (h, g) in mps:
            return form % mps[(h, g)][key]
        return mps_all[(h, g)]["status"] if (h, g) in mps_all else "-"

    for h in heights_of(mps_all):
        q_table.append(["%.2f" % h] + [cell(h, g, "q_rel", "%.4f") for g in gammas])
        gp_table.append(["%.2f" % h] + [cell(h, g, "gamma_prime", "%.3f") if g > 0 else "-" for g in gammas])
    if hs:
        excluded = (" (failed runs left out: %s)" % ", ".join("H = %.2f m, gamma = %.1f" % k
                                                              for k in sorted(failed_parts["MPS"]))
                    if "MPS" in failed_parts else "")
        find += sweep_findings(mps, gammas, excluded)
    else:
        find.append("**No MPS run completed**: no finding on q or gamma' (see 'Failed runs').")
    if foam:
        diffs = ["%+.1f %% at H = %.2f m (MPS %.4f, interFoam %.4f)"
                 % (100 * (mps[(h, 0.0)]["q"] / foam[(h, 0.0)]["q"] - 1), h, mps[(h, 0.0)]["q_rel"],
                    foam[(h, 0.0)]["q_rel"]) for h in heights_of(foam) if (h, 0.0) in mps]
        find.append("**MPS against interFoam, pure water.** q_MPS / q_interFoam - 1: %s." % "; ".join(diffs))
    if mixture:
        rows = []
        for (h, g), rec in sorted(mixture.items()):
            parts_ = ["H = %.2f m, gamma = %.1f: interFoam mixture q/q0 = %.4f" % (h, g, rec["q_rel"])]
            if (h, 0.0) in foam:
                parts_.append("%+.2f %% against interFoam pure water" % (100 * (rec["q"] / foam[(h, 0.0)]["q"] - 1)))
            if (h, g) in mps:
                parts_.append("MPS %+.1f %% against it" % (100 * (mps[(h, g)]["q"] / rec["q"] - 1)))
            rows.append(", ".join(parts_))
        find.append("**Cross-code check for sand (interFoam, column as a homogeneous mixture of density (1 - gamma) "
                    "1000 + gamma 2650 kg/m3, no slip between sand and water).** %s." % "; ".join(rows))
    paired = [k for k in grain if k in mps]
    if paired:
        dq = [(grain[k]["q_rel"] - mps[k]["q_rel"]) / mps[k]["q_rel"] for k in paired]
        dg = [grain[k]["gamma_prime"] - mps[k]["gamma_prime"] for k in paired]
        gd = {h: [grain[(h, g)]["gamma_prime"] / g for g in gammas_of(grain, h)] for h in heights_of(grain)}
        find.append("**With the grain size (sand_drift: sand as a grain volume fraction settling through the water at the "
                    "Richardson-Zaki velocity).** Relative to the density-only runs (%d pairs), q "
                    "changes by %+.1f %% to %+.1f %% (mean %+.1f %%) and gamma' by %+.3f to %+.3f (mean %+.3f); "
                    "gamma'/gamma with it ranges over %s."
                    % (len(paired), 100 * min(dq), 100 * max(dq), 100 * float(np.mean(dq)), min(dg), max(dg),
                       float(np.mean(dg)),
                       ", ".join("%.2f .. %.2f at H = %.2f m" % (min(v), max(v), h) for h, v in gd.items())))
    all_runs = list(mps.values()) + list(grain.values())
    if all_runs:
        worst = max(all_runs, key=lambda r: r["balance"])
        find.append("**Volume balance.** Worst |V(end) - V(0)| / V(0) over the %d completed MPS runs: %.3f %% (H = "
                    "%.2f m, gamma = %.1f); particles lost in all runs together: %d."
                    % (len(all_runs), 100 * worst["balance"], worst["H"], worst["gamma"],
                       sum(r["lost"] for r in all_runs)))
    failed_rows = [[part, "%.2f" % h, "%.1f" % g, rec["status"],
                    "%.3f" % rec["failed_at"] if rec.get("failed_at") is not None else "-", rec["reason"]]
                   for part, recs in failed_parts.items() for (h, g), rec in sorted(recs.items())]
    if failed_rows:
        find.append("**Failed runs (%d): %s.** They have no final q; the tables say 'failed', the figures mark them with "
                    "crosses on the gamma axis, and the table 'Failed runs' gives the solver's reason."
                    % (len(failed_rows), "; ".join("%s H = %s m, gamma = %s" % (r[0], r[1], r[2]) for r in failed_rows)))
    timings = []
    tpath = os.path.join(a.study, "timings.txt")
    if os.path.exists(tpath):
        timings = [line.strip() for line in open(tpath) if line.strip()]

    def value(sweep, k, key, form):  # a run that did not complete shows its status; an absent one "-"
        if sweep and k in sweep:
            return form % sweep[k][key] if sweep[k]["status"] == "completed" else sweep[k]["status"]
        return "-"

    def grain_rows():
        return [["%.2f" % h, "%.1f" % g, value(mps_all, (h, g), "q_rel", "%.4f"),
                 value(grain_all, (h, g), "q_rel", "%.4f"), value(mps_all, (h, g), "gamma_prime", "%.3f"),
                 value(grain_all, (h, g), "gamma_prime", "%.3f")]
                for h in heights_of(grain_all) for g in gammas_of(grain_all, h)]

    cost_rows = [["%.2f" % r["H"], "%.1f" % r["gamma"], str(r["elements"]), str(r["steps"]), "%.0f" % r["wall"],
                  "%.3f" % (100 * r["balance"]), "%d" % r["lost"]] for r in sorted(mps.values(), key=lambda r: (r["H"], r["gamma"]))]
    tables = [("q/q0 (MPS, density only; rows H [m], columns gamma)", ["H"] + ["%.1f" % g for g in gammas], q_table),
              ("gamma' (MPS, density only)", ["H"] + ["%.1f" % g for g in gammas], gp_table)]
    if foam_all:
        tables.append(("interFoam, pure water", ["H", "q [m2/m]", "q/q0", "cells", "wall [s]"],
                       [["%.2f" % h] + [value(foam_all, (h, 0.0), key, form) for key, form in
                                        (("q", "%.5f"), ("q_rel", "%.4f"), ("elements", "%d"), ("wall", "%.0f"))]
                        for h in heights_of(foam_all)]))
    if mixture_all:
        tables.append(("interFoam, homogeneous mixture", ["H", "gamma", "q [m2/m]", "q/q0", "MPS q/q0", "wall [s]"],
                       [["%.2f" % h, "%.1f" % g, value(mixture_all, (h, g), "q", "%.5f"),
                         value(mixture_all, (h, g), "q_rel", "%.4f"), value(mps_all, (h, g), "q_rel", "%.4f"),
                         value(mixture_all, (h, g), "wall", "%.0f")]
                        for (h, g) in sorted(mixture_all)]))
    if grain_all:
        tables.append(("sand_drift (grain size) against density only", ["H", "gamma", "q/q0", "q/q0 sand_drift", "gamma'", "gamma' sand_drift"],
                       grain_rows()))
    if failed_rows:
        tables.append(("Failed runs", ["part", "H", "gamma", "status", "t [s]", "reason (solver or log)"],
                       failed_rows))
    tables.append(("MPS runs (density only): cost and balance",
                   ["H", "gamma", "particles (with walls)", "steps", "wall [s]", "volume balance [%]", "lost"], cost_rows))

    intro = ("The source study (Iwate University abstract, ../shared/source-study) collapses a 0.4 m wide water-sand "
             "column of height H = 5 to 20 cm with sand fraction gamma = 0 to 50 %% (sand = MPS particles of 2650 "
             "kg/m3, placed at random; otherwise like water) onto a 1/10 slope and measures the overflow q into a "
             "reservoir and its sand fraction gamma'. Its figures are not in the text, so the comparison below is with "
             "its stated findings only. Here: scene %s, MPS at l0 = %s (%s), interFoam at %s cells for pure water and "
             "the homogeneous mixture. q is the fluid volume inside the reservoir region at t = end (compare/), q0 = "
             "column width x H." % (a.scene, resolution_of(mps_all, "l0"),
                                    "the study's 800 to 3 200 column particles"
                                    if resolution_of(mps_all, "l0") == "5 mm" else "NOT the study's 5 mm",
                                    resolution_of(foam_all, "cell")))
    md = ["# Sand-water run-up study", "", intro, "", "## Findings", ""] + ["- " + f for f in find] + [""]
    for title, header, rows in tables:
        md += ["## " + title, "", "| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
        md += ["| " + " | ".join(r) + " |" for r in rows] + [""]
    if timings:
        md += ["## Wall time", ""] + ["    " + t for t in timings] + [""]
    md += ["## Figures", ""] + ["![%s](%s)" % (cap, f) for f, cap in figures] + [""]
    open(os.path.join(a.out, "study.md"), "w").write("\n".join(md))

    def inline(text):
        return re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", html.escape(text))

    parts = ["<html><head><meta charset='utf-8'><title>Sand-water run-up study</title><style>body{font-family:sans-serif;"
             "max-width:1100px;margin:auto}td,th{border:1px solid #ccc;padding:2px 6px}table{border-collapse:collapse}"
             "</style></head><body><h1>Sand-water run-up study</h1>", "<p>%s</p>" % html.escape(intro),
             "<h2>Findings</h2><ul>" + "".join("<li>%s</li>" % inline(f) for f in find) + "</ul>"]
    for title, header, rows in tables:
        parts.append("<h2>%s</h2><table><tr>%s</tr>%s</table>" % (
            html.escape(title), "".join("<th>%s</th>" % html.escape(h) for h in header),
            "".join("<tr>%s</tr>" % "".join("<td>%s</td>" % html.escape(c) for c in r) for r in rows)))
    if timings:
        parts.append("<h2>Wall time</h2><pre>%s</pre>" % html.escape("\n".join(timings)))
    parts.append("<h2>Figures</h2>")
    for f, cap in figures:
        data = base64.b64encode(open(os.path.join(a.out, f), "rb").read()).decode()
        parts.append("<figure><img style='max-width:100%%' src='data:image/png;base64,%s'/><figcaption>%s</figcaption>"
                     "</figure>" % (data, html.escape(cap)))
    parts.append("</body></html>")
    open(os.path.join(a.out, "study.html"), "w").write("\n".join(parts))
    print("study: %s" % os.path.join(a.out, "study.html"))


if __name__ == "__main__":
    main()
