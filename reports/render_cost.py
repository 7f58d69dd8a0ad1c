#!/usr/bin/python3
"""Renders the accuracy-cost report of `mpsverify study-cost` (cost.md, self-contained cost.html, PNG figures).

Input: OUT/cost.json, written by `mpsverify study-cost`, and the runs' series.csv. Every error, fit and
statement comes from cost.json; this script computes no metric of its own, it only draws and words them.
Needs Debian's python3-matplotlib and python3-numpy (run with /usr/bin/python3).
"""
import base64
import csv
import html
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOUR = {"mps": "#d62728", "interFoam": "#1f77b4"}
LABEL = {"mps": "MPS", "interFoam": "interFoam"}
CODES = ("mps", "interFoam")


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[k]) for r in body]) for k, name in enumerate(header)}


def measured(runs, code, key):
    """Completed, non-reference runs of a code with a positive value of `key` (log axes); the first replica only."""
    return [r for r in runs if r["code"] == code and not r["reference"] and not r.get("replica")
            and isinstance(r.get(key), (int, float)) and r[key] > 0]


def finish(fig, ax, title, out):
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def figure_error_vs_wall(cost, key, ylabel, title, out):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for code in CODES:
        runs = sorted(measured(cost["runs"], code, key), key=lambda r: r["wall_seconds"])
        if not runs:
            continue
        ax.loglog([r["wall_seconds"] for r in runs], [r[key] for r in runs], "o-", color=COLOUR[code], label=LABEL[code])
        for r in runs:
            ax.annotate(r["level"], (r["wall_seconds"], r[key]), textcoords="offset points", xytext=(4, 4), fontsize=7)
    if key == "front_rms_error":
        ax.axhline(cost["target_front_error"], color="k", ls=":", lw=1,
                   label="target %.3g %%" % (100 * cost["target_front_error"]))
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel(ylabel)
    finish(fig, ax, title, out)


def figure_convergence(cost, out):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for code in CODES:
        runs = sorted(measured(cost["runs"], code, "front_rms_error"), key=lambda r: r["size"])
        if not runs:
            continue
        h = np.array([r["size"] for r in runs])
        ax.loglog(h * 1e3, [r["front_rms_error"] for r in runs], "o", color=COLOUR[code], label=LABEL[code])
        fit = cost["convergence"][code]
        if fit["order"] is not None:
            hh = np.geomspace(h.min(), h.max(), 20)
            ax.loglog(hh * 1e3, fit["coefficient"] * hh ** fit["order"], "--", color=COLOUR[code],
                      label="%s fit: order %.2f (%d runs)" % (LABEL[code], fit["order"], fit["points"]))
    ax.axhline(cost["target_front_error"], color="k", ls=":", lw=1, label="target")
    ax.set_xlabel("l0 or cell size [mm]")
    ax.set_ylabel("front_x RMS relative error vs reference")
    finish(fig, ax, "Error against resolution (observed order of convergence)", out)


def figure_fronts(cost, out):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    shades = {"mps": plt.cm.Reds, "interFoam": plt.cm.Blues}
    for code in CODES:
        runs = sorted((r for r in cost["runs"] if r["code"] == code and r["status"] == "completed"),
                      key=lambda r: -r["size"])
        for k, r in enumerate(runs):
            s = read_csv(os.path.join(r["dir"], "series.csv"))
            shade = shades[code](0.35 + 0.6 * (k + 1) / len(runs))  # darker is finer
            ax.plot(s["t"], s["front_x"], color=shade, lw=2.2 if r["reference"] else 1.0,
                    label="%s %s%s" % (LABEL[code], r["level"], " (reference)" if r["reference"] else ""))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("front_x [m]")
    finish(fig, ax, "Front position of every run (darker: finer)", out)


# The scalars whose grid convergence the figures show (arrival times at single marks, pressure peaks and impact
# times stay in the table), and each wall pressure sensor's plateau mean.
GCI_FIGURES = ("overflow_fraction", "overflow_final", "arrival_mean")


def gci_figure_names(cost):
    present = set()
    for code in CODES:
        present |= set(cost.get("uncertainty", {}).get("per_code", {}).get(code, {}))
    return [n for n in GCI_FIGURES if n in present] + sorted(n for n in present if n.startswith("pressure_plateau_"))


def figure_gci(cost, name, out):
    """Value against resolution for both codes, the extrapolated values as lines, GCI as bars on the finest runs."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for code in CODES:
        g = cost["uncertainty"]["per_code"].get(code, {}).get(name)
        if not g:
            continue
        ladder = sorted(g["ladder"], key=lambda l: l["h"])
        h = np.array([l["h"] for l in ladder]) * 1e3
        replicated = any(len(l.get("replicas", [])) > 1 for l in ladder)
        ax.plot(h, [l["value"] for l in ladder], "o-", color=COLOUR[code],
                label=LABEL[code] + (" (mean of the replicas)" if replicated else ""))
        if replicated:
            for hk, l in zip(h, ladder):
                ax.plot([hk] * len(l["replicas"]), l["replicas"], ".", color=COLOUR[code], alpha=0.5, ms=4)
        if g["phi_ext21"] is not None:
            ax.axhline(g["phi_ext21"], color=COLOUR[code], ls="--", lw=1,
                       label="%s extrapolated %.4g (p = %.2f)" % (LABEL[code], g["phi_ext21"], g["order"]))
            band = g.get("extrapolated_range")
            if band:
                ax.axhspan(band["low_2.5"], band["high_97.5"], color=COLOUR[code], alpha=0.12,
                           label="%s extrapolation, 95 %% range over the replicas" % LABEL[code])
            u = g.get("uncertainty_of_finest_mean") or g["uncertainty21"]
            ax.errorbar([h[0]], [ladder[0]["value"]], yerr=[u], color=COLOUR[code], capsize=5, lw=2,
                        label="%s GCI_fine %.2g %%%s" % (LABEL[code], 100 * g["gci_fine21"],
                                                         " with the replicas' spread" if replicated else ""))
        else:
            ax.plot([], [], " ", label="%s: no estimate (%s)" % (LABEL[code], g["status"]))
    ax.set_xscale("log")
    ax.set_xlabel("l0 or cell size [mm]")
    ax.set_ylabel(name)
    finish(fig, ax, "Grid convergence of %s (Celik et al. 2008)" % name, out)


def figure_cost_own(cost, name, out):
    """Each run's relative error against its own code's extrapolated value, against its wall time (log-log)."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    drawn = False
    for code in CODES:
        g = cost["uncertainty"]["per_code"].get(code, {}).get(name)
        if not g or g.get("phi_ext21") is None:
            continue
        ladder = sorted((l for l in g["ladder"] if l.get("error_vs_extrapolated") and l.get("wall_seconds")),
                        key=lambda l: l["wall_seconds"])
        if not ladder:
            continue
        ax.loglog([l["wall_seconds"] for l in ladder], [l["error_vs_extrapolated"] for l in ladder], "o-",
                  color=COLOUR[code], label="%s (extrapolated %.4g)" % (LABEL[code], g["phi_ext21"]))
        for l in ladder:
            ax.annotate("%.3g mm" % (1e3 * l["h"]), (l["wall_seconds"], l["error_vs_extrapolated"]),
                        textcoords="offset points", xytext=(4, 4), fontsize=7)
        drawn = True
    if not drawn:
        plt.close(fig)
        return False
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("|value - own extrapolated| / |own extrapolated|")
    finish(fig, ax, "Cost of accuracy against each code's own converged %s" % name, out)
    return True


def gci_rows(cost):
    rows = []
    unc = cost.get("uncertainty", {})
    for code in CODES:
        for name, g in sorted(unc.get("per_code", {}).get(code, {}).items()):
            finest = min(g["ladder"], key=lambda l: l["h"]) if g["ladder"] else None
            spread = g.get("finest_spread") or {}
            rows.append([LABEL[code], name, str(len(g["ladder"])), fmt(finest["value"] if finest else None, "%.5g"),
                         g["status"], fmt(g.get("order"), "%.2f"), fmt(g.get("phi_ext21"), "%.5g"),
                         fmt(None if g.get("gci_fine21") is None else 100 * g["gci_fine21"], "%.2f"),
                         fmt(g.get("uncertainty21"), "%.3g"), str(spread.get("count", 1)),
                         fmt(spread.get("standard_deviation"), "%.3g"), fmt(g.get("uncertainty_of_finest_mean"), "%.3g"),
                         fmt(g.get("uncertainty_of_one_finest_run"), "%.3g")])
    between = []
    for name, b in sorted(unc.get("between_codes", {}).items()):
        between.append([name, fmt(b["mps_finest"], "%.5g"), fmt(b["interFoam_finest"], "%.5g"),
                        fmt(b["difference"], "%+.3g"), fmt(b["combined_uncertainty"], "%.3g"),
                        fmt(b.get("combined_uncertainty_one_run"), "%.3g"), b["verdict"]])
    return rows, between


GCI_HEAD = ["code", "quantity", "levels", "finest value", "status", "p", "extrapolated", "GCI_fine [%]", "U_gci (abs)",
            "replicas", "s (finest)", "U of the mean", "U of one run"]
BETWEEN_HEAD = ["quantity", "MPS finest", "interFoam finest", "difference", "sqrt(U_mps^2 + U_foam^2)",
                "the same for one run", "verdict"]


def stage_rows(stages):
    """Top-level stages (with the wall-time share) and their parts (keys 'effect.part'), in that order."""
    wall = stages["wall_seconds"]
    seconds = stages["stage_seconds"]
    top = sorted((k for k in seconds if "." not in k), key=lambda k: -seconds[k])
    rows = []
    for k in top:
        rows.append([k, "%.3f" % seconds[k], "%.1f %%" % (100 * seconds[k] / wall)])
        parts = sorted((p for p in seconds if p.startswith(k + ".")), key=lambda p: -seconds[p])
        for part in parts:
            rows.append(["  " + part, "%.3f" % seconds[part], "%.1f %%" % (100 * seconds[part] / wall)])
        if parts:
            inside = seconds[k] - sum(seconds[p] for p in parts)
            rows.append(["  %s, the rest of it" % k, "%.3f" % inside, "%.1f %%" % (100 * inside / wall)])
    rest = wall - sum(seconds[k] for k in top)
    rows.append(["rest (output, progress, step control)", "%.3f" % rest, "%.1f %%" % (100 * rest / wall)])
    return rows, top, rest


def figure_stages(stages, out):
    _, top, rest = stage_rows(stages)
    seconds = stages["stage_seconds"]
    names = top + ["rest"]
    values = [seconds[k] for k in top] + [rest]
    fig, ax = plt.subplots(figsize=(6.4, 0.35 * len(names) + 1.2))
    ax.barh(names[::-1], values[::-1], color=COLOUR["mps"])
    ax.set_xlabel("wall time [s]")
    ax.grid(alpha=0.3, axis="x")
    ax.set_title("MPS stages, finest run (%s, %.1f s)" % (stages["name"], stages["wall_seconds"]))
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def fmt(v, spec="%.4g"):
    return "-" if v is None else spec % v


def statements(cost):
    target = 100 * cost["target_front_error"]
    lines = []
    for code in CODES:
        c = cost["cheapest_reaching_target"][code]
        if c:
            lines.append("%s: the cheapest run within %.3g %% front error is %s (%s, error %.2f %%), %.2f s wall."
                         % (LABEL[code], target, c["name"], c["level"], 100 * c["front_rms_error"], c["wall_seconds"]))
        else:
            lines.append("%s: no run of the ladder reaches %.3g %% front error (the reference itself excluded)."
                         % (LABEL[code], target))
    overflow = cost.get("cheapest_reaching_target_overflow")
    for code in CODES if overflow else ():
        c = overflow[code]
        if c:
            lines.append("%s: the cheapest run within %.3g %% final-overflow error is %s (%s, error %.2f %%), %.2f s wall."
                         % (LABEL[code], target, c["name"], c["level"], 100 * c["overflow_final_error"], c["wall_seconds"]))
        else:
            lines.append("%s: no run of the ladder reaches %.3g %% final-overflow error (the reference excluded)."
                         % (LABEL[code], target))
    ratio = cost["mps_over_foam_time_ratio"]
    if ratio is not None:
        lines.append("MPS / interFoam wall time at %.3g %% front error: %.3f (MPS %s)."
                     % (target, ratio, "faster" if ratio < 1 else "slower"))
    else:
        lines.append("MPS / interFoam wall time at %.3g %%: not available (a code does not reach the target)." % target)
    for code in CODES:
        fit = cost["convergence"][code]
        if fit["order"] is not None:
            lines.append("%s observed order of convergence of the front error: %.2f (least squares over %d runs%s)%s."
                         % (LABEL[code], fit["order"], fit["points"],
                            "; two points give an exact slope" if fit["points"] == 2 else "",
                            "; negative: on the whole the error against the reference grows with refinement, so this code does not "
                            "converge to the reference's front" if fit["order"] < 0 else ""))
        else:
            lines.append("%s observed order: not available (fewer than two non-reference runs with an error)." % LABEL[code])
    return lines


def main(out_dir):
    cost = json.load(open(os.path.join(out_dir, "cost.json")))
    runs = cost["runs"]
    ref = cost["reference"]
    figures = []
    figure_error_vs_wall(cost, "front_rms_error", "front_x RMS relative error vs reference", "Accuracy against cost: front",
                         os.path.join(out_dir, "cost_front.png"))
    figures.append(("cost_front.png", "Front error against wall time (log-log): the accuracy-cost front of both codes"))
    figure_convergence(cost, os.path.join(out_dir, "convergence.png"))
    figures.append(("convergence.png", "Front error against resolution, with the least-squares order of convergence"))
    if cost["has_reservoir"]:
        figure_error_vs_wall(cost, "overflow_final_error", "final overflow relative error vs reference",
                             "Accuracy against cost: overflow", os.path.join(out_dir, "cost_overflow.png"))
        figures.append(("cost_overflow.png", "Final overflow-volume error against wall time (log-log)"))
    figure_fronts(cost, os.path.join(out_dir, "fronts.png"))
    figures.append(("fronts.png", "front_x(t) of every run; the reference drawn thick"))
    for name in gci_figure_names(cost):
        f = "gci_%s.png" % name
        figure_gci(cost, name, os.path.join(out_dir, f))
        figures.append((f, "%s against resolution; dashed: extrapolated value; bar: GCI_fine on the finest run" % name))
        f = "cost_own_%s.png" % name
        if figure_cost_own(cost, name, os.path.join(out_dir, f)):
            figures.append((f, "%s: each run's error against its own code's extrapolated value, against wall time"
                            % name))
    gci_table, between_table = gci_rows(cost)
    stages = cost.get("mps_finest_stages")
    if stages:
        figure_stages(stages, os.path.join(out_dir, "stages.png"))
        figures.append(("stages.png", "Where the finest MPS run spends its time (run.json stage_seconds)"))

    header = ["code", "level", "size [mm]", "elements", "steps", "wall [s]", "front RMS err", "front max err"]
    if cost["has_reservoir"]:
        header += ["overflow final err", "overflow RMS err"]
    if cost["has_experiment"]:
        header += ["arrival mean dT", "arrival mean |dT|", "arrival RMS"]
    table = []
    for r in runs:
        level = r["level"] + (" (replica %d)" % r["replica"] if r.get("replica") else "")
        row = [LABEL[r["code"]] + (" (reference)" if r["reference"] else ""), level, "%.4g" % (1e3 * r["size"]),
               fmt(r["elements"], "%d"), fmt(r["steps"], "%d"), fmt(r["wall_seconds"], "%.2f"),
               fmt(r["front_rms_error"], "%.4f"), fmt(r["front_max_error"], "%.4f")]
        if cost["has_reservoir"]:
            row += [fmt(r["overflow_final_error"], "%.4f"), fmt(r["overflow_rms_error"], "%.4f")]
        if cost["has_experiment"]:
            row += [fmt(r["arrival_mean"], "%+.3f"), fmt(r["arrival_mean_abs"], "%.3f"), fmt(r["arrival_rms"], "%.3f")]
        if r["status"] != "completed":
            row[0] += " FAILED"
        table.append(row)

    front_definition = next((r["front_metric"] for r in runs if r.get("front_metric")), "")
    setup = [
        "Scene `%s`%s. Reference: the finest interFoam run, %s (%.4g mm); every error is measured against it with "
        "the comparator's metrics (compare/metrics): front error = %s." % (
            cost["scene"], " with " + ", ".join("`%s`" % s for s in cost["sets"]) if cost["sets"] else "", ref["name"],
            1e3 * ref["size"], front_definition.replace("x_mps", "x_run").replace("x_foam", "x_ref")),
        "MPS runs on %d OpenMP thread(s), interFoam on %d MPI process(es); the runs ran one after the other. "
        "Load average (1, 5, 15 min) at the start %s, at the end %s; study %s to %s (UTC). Runs resumed from an "
        "earlier invocation keep their own measurement times (cost.json, runs[].measured)." % (
            cost["mps_threads"], cost["foam_processes"], cost["load_average_start"], cost["load_average_end"],
            cost["study_started"], cost["study_finished"]),
    ]
    if cost["has_experiment"]:
        setup.append("Arrival errors: raw T_sim - T_exp at the Martin & Moyce marks (T = t sqrt(2g/L), no time shift).")
    findings = statements(cost)
    stage_table = stage_rows(stages)[0] if stages else None

    def md_table(head, rows):
        lines = ["| " + " | ".join(c.replace("|", "\\|") for c in head) + " |", "|" + "---|" * len(head)]
        lines += ["| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |" for r in rows]
        return "\n".join(lines)

    title = "%s: what accuracy costs in time" % cost["scene"]
    md = ["# " + title, "", cost.get("description", ""), ""] + [s + "\n" for s in setup]
    md += ["## Findings", ""] + ["- " + s for s in findings] + ["", "## Ladder", "", md_table(header, table), ""]
    gci_note = ("Numerical uncertainty: the grid convergence index of Celik et al. (2008) per code and quantity over "
                "its completed runs (h = l0 or cell size); 'no estimate' where the finest three levels are "
                "oscillatory, divergent, too close (ratio < 1.3) or fewer than three. Where a rung has replicas "
                "(runs whose start differs by a round-off-sized jitter), the GCI is that of the rungs' means and the "
                "finest rung's spread s joins it: U = sqrt(U_gci^2 + U_s^2), U_s = t s / sqrt(N) for the mean and "
                "t s sqrt(1 + 1/N) for one run (Student's t, 95 %).")
    md += ["## Numerical uncertainty", "", gci_note, "", md_table(GCI_HEAD, gci_table), ""]
    if between_table:
        md += ["Between the codes (finest runs):", "", md_table(BETWEEN_HEAD, between_table), ""]
    if stage_table:
        md += ["## MPS stages of the finest run (%s, %.2f s)" % (stages["name"], stages["wall_seconds"]), "",
               md_table(["stage", "seconds", "share of wall"], stage_table), ""]
    md += ["## Figures", ""]
    for f, caption in figures:
        md += ["![%s](%s)" % (caption, f), "", "*%s*" % caption, ""]
    open(os.path.join(out_dir, "cost.md"), "w").write("\n".join(md) + "\n")

    def html_table(head, rows):
        h = "<tr>" + "".join("<th>%s</th>" % html.escape(c) for c in head) + "</tr>"
        body = "".join("<tr>" + "".join("<td>%s</td>" % html.escape(str(c)).replace("  ", "&nbsp;&nbsp;") for c in r)
                       + "</tr>" for r in rows)
        return "<div class='wide'><table>%s%s</table></div>" % (h, body)

    def inline_code(text):
        parts = html.escape(text).split("`")
        return "".join(("<code>%s</code>" if k % 2 else "%s") % p for k, p in enumerate(parts))

    # Readable at a phone's width: the page follows the device width and wide tables scroll inside their box.
    page = ["<!DOCTYPE html><html><head><meta charset='utf-8'>"
            "<meta name='viewport' content='width=device-width, initial-scale=1'><title>%s</title>" % html.escape(title),
            "<style>body{font-family:sans-serif;max-width:64em;margin:1em auto;padding:0 0.5em}"
            "table{border-collapse:collapse}.wide{overflow-x:auto}img{max-width:100%}code{overflow-wrap:anywhere}"
            "td,th{border:1px solid #ccc;padding:3px 6px;font-size:90%}</style></head><body>",
            "<h1>%s</h1><p>%s</p>" % (html.escape(title), html.escape(cost.get("description", "")))]
    page += ["<p>%s</p>" % inline_code(s) for s in setup]
    page += ["<h2>Findings</h2><ul>"] + ["<li>%s</li>" % inline_code(s) for s in findings] + ["</ul>"]
    page += ["<h2>Ladder</h2>", html_table(header, table)]
    page += ["<h2>Numerical uncertainty</h2><p>%s</p>" % html.escape(gci_note), html_table(GCI_HEAD, gci_table)]
    if between_table:
        page += ["<p>Between the codes (finest runs):</p>", html_table(BETWEEN_HEAD, between_table)]
    if stage_table:
        page += ["<h2>MPS stages of the finest run (%s, %.2f s)</h2>" % (html.escape(stages["name"]), stages["wall_seconds"]),
                 html_table(["stage", "seconds", "share of wall"], stage_table)]
    page.append("<h2>Figures</h2>")
    for f, caption in figures:
        data = base64.b64encode(open(os.path.join(out_dir, f), "rb").read()).decode()
        page.append("<figure><img style='max-width:100%%' src='data:image/png;base64,%s'/><figcaption>%s</figcaption>"
                    "</figure>" % (data, html.escape(caption)))
    page.append("</body></html>")
    open(os.path.join(out_dir, "cost.html"), "w").write("\n".join(page))


if __name__ == "__main__":
    main(sys.argv[1])
