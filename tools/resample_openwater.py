#!/usr/bin/env python3
"""Derive the shipped KP505 open-water table from the reference data.

Fits cubic polynomials in J to the digitised KP505 curve (model D = 0.25 m,
../shared/data/propellers/kp505_openwater_d250.csv, digitised from a plot, +-0.005) by least
squares and tabulates them at J = 0.10, 0.15, ..., 0.90. The fit smooths the digitising noise;
its residuals against the digitised points are printed and written into the file's header.

    /usr/bin/python3 tools/resample_openwater.py ../shared/data/propellers/kp505_openwater_d250.csv \
        examples/kcs_kp505/kp505_openwater.csv
"""
import sys

import numpy as np


def main(src, dst):
    data = np.loadtxt(src, delimiter=",", comments="#", skiprows=2)
    J, KT, KQ10 = data.T
    pt, pq = np.polyfit(J, KT, 3), np.polyfit(J, KQ10, 3)
    rt, rq = KT - np.polyval(pt, J), KQ10 - np.polyval(pq, J)
    Jn = np.round(np.arange(0.10, 0.9001, 0.05), 4)
    with open(dst, "w") as f:
        f.write("# KP505, model D = 0.25 m: cubic least-squares fit of the digitised curve in\n")
        f.write("# ../shared/data/propellers/kp505_openwater_d250.csv (digitised from a plot, +-0.005),\n")
        f.write("# resampled at J = 0.10 to 0.90 by tools/resample_openwater.py.\n")
        f.write(f"# fit residuals: KT max {np.abs(rt).max():.4f} rms {np.sqrt((rt**2).mean()):.4f}; "
                f"10KQ max {np.abs(rq).max():.4f} rms {np.sqrt((rq**2).mean()):.4f}\n")
        f.write("J,KT,10KQ\n")
        for j in Jn:
            f.write(f"{j:.2f},{np.polyval(pt, j):.5f},{np.polyval(pq, j):.5f}\n")
    print(f"KT residual max {np.abs(rt).max():.5f}, 10KQ residual max {np.abs(rq).max():.5f}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
