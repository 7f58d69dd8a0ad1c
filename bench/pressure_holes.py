#!/usr/bin/env python3
"""Pressure holes in the particle snapshots of an MPS run: fluid particles that carry p = 0 (the free-surface
condition) although they lie at least DEPTH spacings below the local top of the water, inside a box. A settling
pool should have none; under the number-density surface criterion a rarefied interior takes p = 0 and its neighbours
are drawn onto it.

Usage: bench/pressure_holes.py RUN_DIR L0 XMIN XMAX YMIN [DEPTH=3] [FROM_TIME=0]
Prints per snapshot (from FROM_TIME on): time, fluid particles in the box, how many carry p = 0, and how many of
those are holes (at least DEPTH l0 under the highest particle within one l0 of their x)."""
import re
import sys

import meshio
import numpy as np


def holes(path, l0, box, depth):
    m = meshio.read(path)
    x, y = m.points[:, 0], m.points[:, 1]
    p = m.point_data["pressure"]
    xmin, xmax, ymin = box
    inside = (x > xmin) & (x < xmax) & (y > ymin)
    order = np.argsort(x)
    xs, ys = x[order], y[order]
    dry = inside & (p == 0.0)
    count = 0
    for i in np.where(dry)[0]:
        lo, hi = np.searchsorted(xs, x[i] - l0), np.searchsorted(xs, x[i] + l0)
        if ys[lo:hi].max() - y[i] >= depth * l0:
            count += 1
    return int(inside.sum()), int(dry.sum()), count


def main():
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    run, l0, xmin, xmax, ymin = sys.argv[1], *map(float, sys.argv[2:6])
    depth = float(sys.argv[6]) if len(sys.argv) > 6 else 3.0
    start = float(sys.argv[7]) if len(sys.argv) > 7 else 0.0
    pvd = open(run + "/particles.pvd").read()
    print("t [s]  in box  p = 0  holes")
    for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd):
        if float(t) < start:
            continue
        n, zero, h = holes(run + "/" + f, l0, (xmin, xmax, ymin), depth)
        print("%5.2f %7d %6d %6d" % (float(t), n, zero, h))


if __name__ == "__main__":
    main()
