#!/usr/bin/env python3
"""Figure of docs/validation.md section 6: the vortex lattice's open-water points against the
reference data of the three propellers.

    python3 tools/plot_vlm_openwater.py SHARED_DATA DOCS_RESULTS OUT.png

SHARED_DATA is ../shared/data (the DTMB 4119 measurements and the KP505 curve are read from its
propellers/ folder); DOCS_RESULTS holds the lattice's vlm_dtmb4119.csv, vlm_b5_80.csv and
vlm_kp505_equivalent.csv (`propwave openwater --format csv`), the same with the force-free wake
(vlm_*_force_free.csv, `--setting wake_alignment=force_free`; open markers) and the B-series
polynomials' bseries_b5_80.csv (`propwave bseries --format csv`).
"""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from plot_common import read_columns as read, run, save  # noqa: E402


def panel(ax, title, ref_J, ref_kt, ref_kq, ref_label, lat, free):
    ax.plot(ref_J, ref_kt, "k-", label=f"$K_T$, {ref_label}")
    ax.plot(ref_J, ref_kq, "k--", label=f"$10K_Q$, {ref_label}")
    ax.plot(lat["J"], lat["KT"], "bo", label="$K_T$, vlm")
    ax.plot(lat["J"], lat["10KQ"], "rs", label="$10K_Q$, vlm")
    ax.plot(free["J"], free["KT"], "bo", mfc="none", label="$K_T$, vlm, force-free wake")
    ax.plot(free["J"], free["10KQ"], "rs", mfc="none", label="$10K_Q$, vlm, force-free wake")
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("J")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)


def main(shared, results, out):
    props = os.path.join(shared, "propellers")
    fig, axs = plt.subplots(1, 3, figsize=(13, 4.2))
    m = read(os.path.join(props, "dtmb4119_openwater.csv"))
    lattice = {name: (read(os.path.join(results, f"vlm_{name}.csv")), read(os.path.join(results, f"vlm_{name}_force_free.csv")))
               for name in ("dtmb4119", "b5_80", "kp505_equivalent")}
    panel(axs[0], "DTMB 4119 (no calibration)", m["J"], m["KT"], m["10KQ"], "measured", *lattice["dtmb4119"])
    b = read(os.path.join(results, "bseries_b5_80.csv"))
    panel(axs[1], "Wageningen B5-80, P/D 1.0", b["J"], b["KT"], b["10KQ"], "B-series polynomials", *lattice["b5_80"])
    k = read(os.path.join(props, "kp505_openwater_d250.csv"))
    panel(axs[2], "KP505-equivalent (calibrated with the frozen wake)", k["J"], k["KT"], k["10KQ"], "KP505",
          *lattice["kp505_equivalent"])
    fig.suptitle("Vortex lattice, steady open water (leading-edge suction off)")
    save(fig, out)


if __name__ == "__main__":
    run(main, 3, __doc__)
