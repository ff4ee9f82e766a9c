#!/usr/bin/env python3
"""Derive the shipped KCS station table from the NMRI offsets.

Reads the NMRI body-plan offsets (../shared/data/kcs/kcs.fix: 57 stations x 100 points, full
scale, x from AP, z above base), scales them to the model (1/31.6 by default) and resamples
each station's polyline: every run on the centre plane (y = 0) keeps its two ends, every lobe
(y > 0) is resampled by arc length. Only points up to 1.5 T above the base are kept (the
computations never need the deck). Writes the project's station CSV (x, y, z in m).

    /usr/bin/python3 tools/resample_hull.py ../shared/data/kcs/kcs.fix \
        examples/kcs_kp505/kcs_stations_model.csv --scale 31.6 --points 40
"""
import argparse

import numpy as np


def read_fix(path):
    lines = open(path).read().split("\n")
    name = lines[0].strip()
    v = " ".join(lines[1:]).split()
    n = int(float(v[0]))
    i = 1
    stations = []
    for _ in range(n):
        x, m = float(v[i]), int(float(v[i + 1]))
        i += 2
        b = np.array(v[i:i + m], float)
        i += m
        z = np.array(v[i:i + m], float)
        i += m
        stations.append((x, b, z))
    return name, stations


def resample(b, z, npts, zmax):
    keep = z <= zmax
    # cut at zmax (interpolate the crossing)
    idx = np.argmax(~keep) if not keep.all() else len(z)
    b, z = list(b[:idx]), list(z[:idx])
    if idx < len(keep) and idx > 0:
        pass
    pts = np.array([b, z]).T
    out = []
    runs = []
    cur = [0]
    for k in range(1, len(pts)):
        same = (pts[k, 0] > 0) == (pts[cur[-1], 0] > 0)
        if same:
            cur.append(k)
        else:
            runs.append(cur)
            cur = [cur[-1], k] if pts[k, 0] > 0 else [k - 1, k]
    runs.append(cur)
    total = sum(np.sum(np.hypot(*np.diff(pts[r], axis=0).T)) for r in runs if pts[r[-1], 0] > 0 or pts[r[0], 0] > 0)
    for r in runs:
        seg = pts[r]
        lobe = (seg[:, 0] > 0).any()
        if not lobe:
            out += [seg[0], seg[-1]]
            continue
        s = np.concatenate([[0], np.cumsum(np.hypot(*np.diff(seg, axis=0).T))])
        n = max(4, int(round(npts * s[-1] / max(total, 1e-12))))
        t = np.linspace(0, s[-1], n + 1)
        out += [np.array([np.interp(q, s, seg[:, 0]), np.interp(q, s, seg[:, 1])]) for q in t]
    res = [out[0]]
    for p in out[1:]:
        if np.hypot(*(p - res[-1])) > 1e-9:
            res.append(p)
    return np.array(res)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fix")
    ap.add_argument("out")
    ap.add_argument("--scale", type=float, default=31.6)
    ap.add_argument("--points", type=int, default=40)
    ap.add_argument("--draft", type=float, default=10.8, help="full-scale draft, for the 1.5 T cut")
    a = ap.parse_args()
    name, st = read_fix(a.fix)
    with open(a.out, "w") as f:
        f.write(f"# {name}: NMRI body-plan offsets (Gothenburg 2000 / Tokyo workshop files, ../shared/data/kcs/kcs.fix)\n")
        f.write(f"# scaled 1/{a.scale:g} and resampled by tools/resample_hull.py ({a.points} points per station, up to 1.5 T)\n")
        f.write("# hull frame: x from the AP (FP at Lpp), y half-breadth, z above the base line; metres at model scale\n")
        f.write("x,y,z\n")
        for x, b, z in st:
            p = resample(b, z, a.points, 1.5 * a.draft)
            for y, zz in p:
                f.write(f"{x / a.scale:.6f},{y / a.scale:.6f},{zz / a.scale:.6f}\n")


if __name__ == "__main__":
    main()
