#!/usr/bin/python3
"""Renders the comparison report (report.md, self-contained report.html) and its PNG figures.

Input: OUT/compare_inputs.json, OUT/metrics.json and (scenes with wall pressure sensors) OUT/pressure.csv, all
written by `mpsverify compare`. All numbers come from those files and the runs' series.csv; this script computes
no metric and filters no signal of its own.
Needs Debian's python3-matplotlib, python3-numpy and python3-meshio (run with /usr/bin/python3).
"""
import base64
import csv
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402

MPS_COLOUR = "#d62728"
FOAM_COLOUR = "#1f77b4"


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[k]) for r in body]) for k, name in enumerate(header)}


def fluid_volume(series):
    return series["fluid_volume"]


def finish(fig, ax, title, out):
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def figure_front(inputs, mps, foam, out):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ref = inputs.get("reference")
    if ref:
        scale, length = math.sqrt(2.0 * ref["g"] / ref["length"]), ref["length"]
        exp = read_csv(ref["front_csv"])
        ax.plot(exp["T"], exp["Z"], "ko", mfc="none", label="Martin & Moyce (1952)")
        ax.plot(mps["t"] * scale, mps["front_x"] / length, color=MPS_COLOUR, label="MPS")
        ax.plot(foam["t"] * scale, foam["front_x"] / length, color=FOAM_COLOUR, label="interFoam")
        ax.set_xlabel("T = t sqrt(2g/L)")
        ax.set_ylabel("Z = x / L")
    else:
        ax.plot(mps["t"], mps["front_x"], color=MPS_COLOUR, label="MPS")
        ax.plot(foam["t"], foam["front_x"], color=FOAM_COLOUR, label="interFoam")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("front x [m]")
    finish(fig, ax, "Surge front", out)


def figure_overflow(mps, foam, out):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(mps["t"], mps["overflow_volume"], color=MPS_COLOUR, label="MPS, total")
    if np.any(mps["overflow_sand_volume"] > 0):
        ax.plot(mps["t"], mps["overflow_sand_volume"], "--", color=MPS_COLOUR, label="MPS, sand")
    ax.plot(foam["t"], foam["overflow_volume"], color=FOAM_COLOUR, label="interFoam")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("overflow volume q [m$^2$]")
    finish(fig, ax, "Volume in the reservoir", out)


def figure_volume(mps, foam, out):
    fig, ax = plt.subplots(figsize=(6.4, 3.2))
    for s, colour, name in ((mps, MPS_COLOUR, "MPS"), (foam, FOAM_COLOUR, "interFoam")):
        v = fluid_volume(s)
        ax.plot(s["t"], 100.0 * (v - v[0]) / v[0], color=colour, label=name)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("V(t)/V(0) - 1 [%]")
    finish(fig, ax, "Volume balance", out)


def figure_snapshots(inputs, out):
    snaps = inputs["snapshots"]
    if not snaps:
        return False
    walls = meshio.read(inputs["mps"]["walls_vtu"]) if inputs["mps"].get("walls_vtu") else None
    cols = 2 if len(snaps) > 1 else 1
    rows = (len(snaps) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.0 * cols, 3.6 * rows), squeeze=False)
    for ax in axes.flat[len(snaps):]:
        ax.axis("off")
    for ax, s in zip(axes.flat, snaps):
        cells = read_csv(s["foam_csv"])
        tri = matplotlib.tri.Triangulation(cells["x"], cells["y"])
        # Drop the triangles that bridge removed (solid) cells of a staircase mesh.
        cell = float(np.median(np.diff(np.unique(np.round(cells["x"], 9)))))
        pts = np.stack([cells["x"], cells["y"]], axis=1)[tri.triangles]
        edges = np.max(np.linalg.norm(pts - np.roll(pts, 1, axis=1), axis=2), axis=1)
        tri.set_mask(edges > 1.6 * cell)
        # alpha.water as a field, so that a smeared mixture (alpha < 0.5) stays visible; the 0.5 contour on top.
        alpha = np.clip(cells["alpha"], 0.0, 1.0)
        # The top level a hair above 1: a triangle whose corners all sit at exactly 1 (the bulk of the water) lies on
        # the last level and would be left unfilled.
        levels = np.append(np.linspace(0.0, 1.0, 21)[:-1], 1.0 + 1e-9)
        field = ax.tricontourf(tri, alpha, levels=levels, cmap="Blues", vmin=0.0, vmax=1.0, zorder=1)
        ax.tricontour(tri, alpha, levels=[0.5], colors=[FOAM_COLOUR], linewidths=0.8, zorder=3)
        bar = fig.colorbar(field, ax=ax, fraction=0.03, pad=0.02, ticks=[0.0, 0.5, 1.0])
        bar.set_label("alpha.water", fontsize=7)
        bar.ax.tick_params(labelsize=6)
        m = meshio.read(s["mps_vtu"])
        material = m.point_data["material"].astype(int)
        colours = np.where(material == 1, "#8c564b", MPS_COLOUR)
        ax.scatter(m.points[:, 0], m.points[:, 1], c=colours, s=0.8, linewidths=0, zorder=2)
        if walls is not None:
            ax.scatter(walls.points[:, 0], walls.points[:, 1], c="0.45", s=0.5, linewidths=0, zorder=0)
        ax.set_aspect("equal")
        ax.set_title("t = %.3f s (interFoam at %.3f s)" % (s["t_mps"], s["t_foam"]), fontsize=9)
    fig.suptitle("interFoam alpha.water (blue, 0..1; line: alpha = 0.5) and MPS particles (red: water, brown: sand; "
                 "grey: walls)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return True


def read_pressure(path):
    """OUT/pressure.csv (long form: sensor,source,T,P,P_filtered) as {(sensor, source): {"T", "P", "P_filtered"}}."""
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    signals = {}
    for r in rows:
        s = signals.setdefault((r["sensor"], r["source"]), {"T": [], "P": [], "P_filtered": []})
        for key in ("T", "P", "P_filtered"):
            s[key].append(float(r[key]))
    return {k: {name: np.array(v) for name, v in s.items()} for k, s in signals.items()}


def code_label(code):
    return {"mps": "MPS"}.get(code, code)


def sensor_placement(sensor):
    """The sensor's face in words: the wall x and y range of a vertical face, else its endpoints."""
    (x0, y0), (x1, y1) = sensor["from"], sensor["to"]
    if x0 == x1:
        return "wall x = %.4g m, y = %.4g to %.4g m" % (x0, min(y0, y1), max(y0, y1))
    if y0 == y1:
        return "wall y = %.4g m, x = %.4g to %.4g m" % (y0, min(x0, x1), max(x0, x1))
    return "face (%.4g, %.4g) to (%.4g, %.4g) m" % (x0, y0, x1, y1)


def figure_pressure(pressure, sensor, signals, out):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    name = sensor["name"]
    ax.axvspan(*pressure["plateau"], color="0.85", alpha=0.5, lw=0, label="plateau window")
    for code, colour in zip(pressure["codes"], (MPS_COLOUR, FOAM_COLOUR)):
        s = signals.get((name, code))
        if s is None:
            continue
        ax.plot(s["T"], s["P"], color=colour, lw=0.6, alpha=0.5, label="%s, raw" % code_label(code))
        ax.plot(s["T"], s["P_filtered"], color=colour, lw=2.0, label="%s, filtered" % code_label(code))
    exp = signals.get((name, "experiment"))
    if exp is not None:
        ax.plot(exp["T"], exp["P"], "ko", ms=3, mfc="none", label="experiment", zorder=4)
        ax.plot(exp["T"], exp["P_filtered"], "k--", lw=1.2, label="experiment, filtered", zorder=5)
    ax.axhline(pressure["impact_level"], color="0.4", lw=0.6, ls=":")
    ax.set_xlabel("T = t sqrt(g/H)")
    ax.set_ylabel("P = p / (rho g H)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    ax.set_title("Sensor %s: %s (H = %.4g m, filter sigma = %.3g in T)"
                 % (name, sensor_placement(sensor), pressure["height"], pressure["filter_width"]), fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def pressure_text(pressure):
    """What the pressure metrics compared: scales, filter and windows, in one paragraph."""
    return ("Wall pressures in T = t sqrt(g/H) and P = p / (rho g H), H = %.4g m, rho = %.4g kg/m3, g = %.4g m/s2. "
            "One low-pass filter for both codes and the experiment: a Gaussian kernel smoother in T with "
            "sigma = %.3g (filter width), each sample weighted by its share of time, truncated at 4 sigma. "
            "First impact: the filtered P reaches %.3g; "
            "plateau window T in [%.3g, %.3g]; RMS and noise window T in [%.3g, %.3g]."
            % (pressure["height"], pressure["density"], pressure["g"], pressure["filter_width"],
               pressure["impact_level"], pressure["plateau"][0], pressure["plateau"][1], pressure["window"][0],
               pressure["window"][1]))


def fmt_value(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return "%.4g" % v
    return str(v)


def main(out_dir):
    inputs = json.load(open(os.path.join(out_dir, "compare_inputs.json")))
    metrics = json.load(open(os.path.join(out_dir, "metrics.json")))
    mps = read_csv(inputs["mps"]["series"])
    foam = read_csv(inputs["foam"]["series"])
    figures = []
    figure_front(inputs, mps, foam, os.path.join(out_dir, "front.png"))
    figures.append(("front.png", "Front position of both codes" + (" with the experiment" if inputs.get("reference") else "")))
    if inputs["has_reservoir"]:
        figure_overflow(mps, foam, os.path.join(out_dir, "overflow.png"))
        figures.append(("overflow.png", "Overflow volume against time"))
    figure_volume(mps, foam, os.path.join(out_dir, "volume.png"))
    figures.append(("volume.png", "Fluid volume in the domain against time"))
    if figure_snapshots(inputs, os.path.join(out_dir, "snapshots.png")):
        figures.append(("snapshots.png", "Side-by-side snapshots"))
    pressure = inputs.get("pressure")
    sensor_rows = []
    if pressure:
        signals = read_pressure(pressure["file"])
        for sensor in pressure["sensors"]:
            f = "pressure_%s.png" % sensor["name"]
            figure_pressure(pressure, sensor, signals, os.path.join(out_dir, f))
            figures.append((f, "Wall pressure at sensor %s (%s): raw (thin) and filtered (thick) P of both codes%s"
                            % (sensor["name"], sensor_placement(sensor),
                               ", the experiment's points" if sensor["reference"] else "")))
            sensor_rows.append([sensor["name"], "(%.4g, %.4g)" % tuple(sensor["from"]),
                                "(%.4g, %.4g)" % tuple(sensor["to"]), sensor_placement(sensor),
                                sensor["reference"] or "none"])

    baseline = metrics.get("baseline")
    passed = metrics["passed"] and (baseline is None or baseline["passed"])
    verdict = "PASS" if passed else "FAIL"
    drift_header = ["quantity", "code", "probe", "baseline", "now", "change", "allowed change", "result"]
    drift_rows = []
    if baseline:
        for q in baseline["quantities"]:
            drift_rows.append([q["name"], q["code"], q.get("probe", ""), fmt_value(q["baseline"]),
                               fmt_value(q["now"]), fmt_value(q["change"]), fmt_value(q["allowed"]),
                               {"drift": "FAIL", "missing": "FAIL"}.get(q["state"], q["state"])])
        baseline_text = ("Against the baseline `%s` (%s): %d quantities, %d drifted. A quantity may change by its "
                         "[drift] tolerance where the scene sets one, otherwise by %s of its baseline value."
                         % (baseline["file"], baseline.get("revision", ""), len(baseline["quantities"]),
                            baseline["failures"], fmt_value(baseline["relative"])))
    runs = [("MPS", inputs["mps"]["run"], "l0"), ("interFoam", inputs["foam"]["run"], "cell")]
    with_uncertainty = any(m.get("numerical_uncertainty") is not None or m.get("uncertainty_note")
                           for m in metrics["metrics"])
    with_probe = any(m.get("probe") for m in metrics["metrics"])
    metric_rows = []
    for m in metrics["metrics"]:
        row = [m["name"], m["code"]] + ([m.get("probe", "")] if with_probe else []) + [
            fmt_value(m["value"]), fmt_value(m["tolerance"]), {True: "pass", False: "FAIL", None: "info"}[m["pass"]]]
        if with_uncertainty:
            u = m.get("numerical_uncertainty")
            row += [fmt_value(u) if u is not None else "", m.get("within_numerical_uncertainty") or
                    m.get("uncertainty_note", "")]
        metric_rows.append(row + [m["description"]])
    cost_rows = []
    for name, run, key in runs:
        res = run.get(key)
        cost_rows.append([name, "%s = %s m" % (key, fmt_value(res)), fmt_value(run.get("elements")),
                          fmt_value(run.get("steps")), fmt_value(run.get("wall_seconds"))])
    arrival_tables = []
    for code, a in metrics.get("front_arrival", {}).items():
        rows = [[fmt_value(k["Z"]), fmt_value(k["T_exp"]), fmt_value(k["T_sim"]), fmt_value(k["error"])]
                for k in a["marks"]]
        arrival_tables.append((code, a, rows))

    def md_table(header, rows):
        lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |" for r in rows]
        return "\n".join(lines)

    metric_header = ["metric", "code"] + (["probe"] if with_probe else []) + ["value", "tolerance", "result"]
    if with_uncertainty:
        metric_header += ["numerical uncertainty", "difference within it"]
    metric_header += ["definition"]
    cost_header = ["code", "resolution", "elements", "steps", "wall time [s]"]
    arrival_header = ["Z", "T_exp", "T_sim", "T_sim - T_exp"]
    sensor_header = ["sensor", "face from (x, y) [m]", "face to (x, y) [m]", "placement", "experiment table"]
    md = ["# %s: MPS vs interFoam — %s" % (inputs["scene"], verdict), "", inputs.get("description", ""), "",
          "Scene file: `%s`" % inputs["scene_file"], "", "## Metrics", "", md_table(metric_header, metric_rows), "",
          "## Cost", "", md_table(cost_header, cost_rows), ""]
    if baseline:
        md += ["## Change since the baseline", "", baseline_text, "", md_table(drift_header, drift_rows), ""]
    if pressure:
        md += ["## Wall pressure sensors", "", pressure_text(pressure), "", md_table(sensor_header, sensor_rows), ""]
    for code, a, rows in arrival_tables:
        md += ["## Front arrival, %s (raw, no time shift)" % code, "",
               "Reached %d marks: mean %+.3f, mean |error| %.3f, RMS %.3f" % (a["reached"], a["mean"], a["mean_abs"], a["rms"]),
               "", md_table(arrival_header, rows), ""]
    md += ["## Figures", ""]
    for f, caption in figures:
        md += ["![%s](%s)" % (caption, f), "", "*%s*" % caption, ""]
    open(os.path.join(out_dir, "report.md"), "w").write("\n".join(md) + "\n")

    def html_table(header, rows, fail_col=None):
        h = "<tr>" + "".join("<th>%s</th>" % html.escape(c) for c in header) + "</tr>"
        body = ""
        for r in rows:
            cls = ' class="fail"' if fail_col is not None and r[fail_col] == "FAIL" else ""
            body += "<tr%s>" % cls + "".join("<td>%s</td>" % html.escape(str(c)) for c in r) + "</tr>"
        return "<div class='wide'><table>%s%s</table></div>" % (h, body)

    # Readable at a phone's width: the page follows the device width and wide tables scroll inside their box.
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'>"
             "<meta name='viewport' content='width=device-width, initial-scale=1'><title>%s</title>"
             % html.escape(inputs["scene"]),
             "<style>body{font-family:sans-serif;max-width:60em;margin:1em auto;padding:0 0.5em}"
             "table{border-collapse:collapse}.wide{overflow-x:auto}code{overflow-wrap:anywhere}"
             "td,th{border:1px solid #ccc;padding:3px 6px;font-size:90%}tr.fail{background:#fdd}"
             ".verdict{font-size:150%;font-weight:bold;color:" + ("#080" if passed else "#c00") + "}</style>"
             "</head><body>",
             "<h1>%s: MPS vs interFoam</h1><p class='verdict'>%s</p>" % (html.escape(inputs["scene"]), verdict),
             "<p>%s</p><p>Scene file: <code>%s</code></p>" % (html.escape(inputs.get("description", "")),
                                                           html.escape(inputs["scene_file"])),
             "<h2>Metrics</h2>", html_table(metric_header, metric_rows, metric_header.index("result")),
             "<h2>Cost</h2>", html_table(cost_header, cost_rows)]
    if baseline:
        parts += ["<h2>Change since the baseline</h2>", "<p>%s</p>" % html.escape(baseline_text),
                  html_table(drift_header, drift_rows, drift_header.index("result"))]
    if pressure:
        parts += ["<h2>Wall pressure sensors</h2>", "<p>%s</p>" % html.escape(pressure_text(pressure)),
                  html_table(sensor_header, sensor_rows)]
    for code, a, rows in arrival_tables:
        parts += ["<h2>Front arrival, %s (raw, no time shift)</h2>" % html.escape(code),
                  "<p>Reached %d marks: mean %+.3f, mean |error| %.3f, RMS %.3f</p>" % (a["reached"], a["mean"], a["mean_abs"], a["rms"]),
                  html_table(arrival_header, rows)]
    parts.append("<h2>Figures</h2>")
    for f, caption in figures:
        data = base64.b64encode(open(os.path.join(out_dir, f), "rb").read()).decode()
        parts.append("<figure><img style='max-width:100%%' src='data:image/png;base64,%s'/><figcaption>%s</figcaption></figure>"
                     % (data, html.escape(caption)))
    parts.append("</body></html>")
    open(os.path.join(out_dir, "report.html"), "w").write("\n".join(parts))


if __name__ == "__main__":
    main(sys.argv[1])
