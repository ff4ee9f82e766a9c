#!/usr/bin/env python3
"""Figure of docs/cfd.md: the recorded RANS motion run of the reference case (1.15, 1/60,
heave + pitch) against the vortex lattice and the quasi-steady model on the same case.

    python3 tools/plot_cfd_motion.py RANS_TIMESERIES VLM_TIMESERIES QS_TIMESERIES T_START T_END OUT.png

Each time series is a propwave time-series CSV (t, zeta, z, theta, z_hub, T, Q, KT, KQ, Fy,
Fz, My, Mz; '#' comment lines). All three use the same kinematics and time origin (the wave
crest convention of docs/conventions.md), so they are drawn over the same times: the RANS
run's analysis window [T_START, T_END] in seconds.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path, t0, t1):
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    out = {k: [] for k in rows[0]}
    for r in rows:
        t = float(r["t"])
        if t0 - 1e-12 <= t <= t1 + 1e-12:
            for k, v in r.items():
                out[k].append(float(v))
    if not out["t"]:
        sys.exit(f"{path}: no samples between {t0} and {t1} s")
    return out


def main(argv):
    if len(argv) != 7:
        sys.exit(__doc__)
    rans_f, vlm_f, qs_f, t0, t1, out = argv[1], argv[2], argv[3], float(argv[4]), float(argv[5]), argv[6]
    rans, vlm, qs = read(rans_f, t0, t1), read(vlm_f, t0, t1), read(qs_f, t0, t1)
    fig, ax = plt.subplots(3, 1, figsize=(8, 8.5), sharex=True)
    ax[0].plot(rans["t"], [1000 * z for z in rans["z_hub"]], color="k", label="hub heave [mm]")
    ax0b = ax[0].twinx()
    ax0b.plot(rans["t"], [math.degrees(a) for a in rans["theta"]], color="tab:gray", ls="--", label="pitch [deg]")
    ax[0].set_ylabel("hub heave [mm]")
    ax0b.set_ylabel("pitch, bow down [deg]")
    ax[0].set_title("KCS/KP505, lambda/L = 1.15, H/lambda = 1/60, heave + pitch about the propeller")
    lines = ax[0].get_lines() + ax0b.get_lines()
    ax[0].legend(lines, [ln.get_label() for ln in lines], loc="upper right", fontsize=8)
    models = ((rans, "RANS coarse", "k"), (vlm, "vlm", "tab:blue"), (qs, "quasi-steady", "tab:orange"))
    for d, name, color in models:
        ax[1].plot(d["t"], d["KT"], lw=0.8, color=color, label=name)
        ax[2].plot(d["t"], d["Fz"], lw=0.8, color=color, label=name)
    ax[1].set_ylabel("K_T")
    ax[1].legend(loc="upper right", fontsize=8)
    ax[2].set_ylabel("F_z, shaft frame [N]")
    ax[2].set_xlabel("t [s]")
    ax[2].legend(loc="upper right", fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out + ".tmp.png", dpi=110)
    os.replace(out + ".tmp.png", out)  # no half-written figure


if __name__ == "__main__":
    main(sys.argv)
