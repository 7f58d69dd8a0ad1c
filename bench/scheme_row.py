"""What a row of the scheme benchmarks (bench/schemes.sh, bench/schemes_impact.sh) reads of one variant: its run.json,
the metrics of its comparison (none where the comparison failed), its wall-time ratio to the standard scheme and its
status."""
import json


def load(run_dir, base):
    run = json.load(open(run_dir + "/run.json"))
    try:
        metrics = json.load(open(run_dir + ".compare/metrics.json"))["metrics"]
    except (OSError, ValueError, KeyError):
        metrics = []
    ratio = "" if not base else " (%.2fx)" % (run["wall_seconds"] / float(base))
    return run, metrics, ratio, run.get("status", "?")
