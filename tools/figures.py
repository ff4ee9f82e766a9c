#!/usr/bin/env python3
"""Figures of a propwave study folder (written by `propwave run`).

    python3 tools/figures.py OUT_DIR

Reads OUT_DIR/summary.csv, selfprop.csv, openwater.csv, summary.json and timeseries/*.csv and
writes PNG files into OUT_DIR/figures/. Needs numpy and matplotlib (Debian: python3-matplotlib).
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MOTIONS = ["none", "heave", "pitch", "heave+pitch"]
STYLE = {"none": ("k", "o", "-"), "heave": ("tab:blue", "s", "--"),
         "pitch": ("tab:orange", "^", "-."), "heave+pitch": ("tab:red", "D", ":")}


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    head, body = rows[0], rows[1:]
    out = []
    for r in body:
        d = {}
        for k, v in zip(head, r):
            try:
                d[k] = float(v)
            except ValueError:
                d[k] = v
        out.append(d)
    return out


def steepness_label(h):
    inv = 1.0 / h
    return f"1/{round(inv)}" if abs(inv - round(inv)) < 1e-6 * inv else f"{h:.4g}"


def save(fig, outdir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, name), dpi=110)
    plt.close(fig)


def fig_openwater(d, outdir, meta):
    ow = read_csv(os.path.join(d, "openwater.csv"))
    sp = read_csv(os.path.join(d, "selfprop.csv"))
    J = [r["J"] for r in ow]
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.plot(J, [r["KT"] for r in ow], "k-", label="$K_T$")
    ax.plot(J, [10 * r["KQ"] for r in ow], "b--", label="$10K_Q$")
    ax.plot(J, [r["eta0"] for r in ow], "g-.", label=r"$\eta_0$")
    for r in sp:
        ax.plot(r["J"], r["KT"], "ro", ms=5)
        ax.annotate(f"{r['lambda_L']:.2f}, {steepness_label(r['H_lambda'])}", (r["J"], r["KT"]),
                    textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_xlabel("J")
    ax.set_title(f"Open water of {meta['propeller']['name']} and operating points (red)")
    ax.grid(alpha=0.3)
    ax.legend()
    save(fig, outdir, "openwater.png")


def fig_motions(d, meta, outdir):
    """Transfer functions: the source's curve (transfer_functions.csv), the study's wave lengths,
    and a reference table when the case names one."""
    tf_path = os.path.join(d, "transfer_functions.csv")
    curve = read_csv(tf_path) if os.path.exists(tf_path) else []
    ref_path = os.path.join(d, "reference_motions.csv")
    ref = read_csv(ref_path) if os.path.exists(ref_path) else []
    pts = meta["motions"]["transfer_functions"]
    fig, axs = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    src = meta["motions"]["source"]
    def shown(key, v):
        # pitch lags drawn in [-pi/2, 3pi/2) so that the curve does not jump at +-pi
        return v + 2 * math.pi if key == "pitch_phase" and v < -0.5 * math.pi else v

    for (ax, key, lab) in [(axs[0][0], "heave_amp", "heave $z_a/\\zeta_a$"),
                           (axs[0][1], "pitch_amp", "pitch $\\theta_a/(k\\zeta_a)$"),
                           (axs[1][0], "heave_phase", "heave lag $\\phi_h$ [rad]"),
                           (axs[1][1], "pitch_phase", "pitch lag $\\phi_p$ [rad]")]:
        if curve:
            ax.plot([r["lambda_L"] for r in curve], [shown(key, r[key]) for r in curve], "b-", label=src)
        ax.plot([r["lambda_L"] for r in pts], [shown(key, r[key]) for r in pts], "bo", label="study cases")
        if ref:
            ax.plot([r["lambda_L"] for r in ref], [shown(key, r[key]) for r in ref], "rs", label="reference table")
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    for ax in axs[1]:
        ax.set_xlabel("$\\lambda/L$")
    axs[0][0].legend(fontsize=8)
    fig.suptitle(f"Heave and pitch in head waves (phases: lags behind the wave at the CG)")
    save(fig, outdir, "motions.png")
    if curve and "sigma_aw" in curve[0]:
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        for key in [k for k in curve[0] if k.startswith("sigma_aw")]:
            ax.plot([r["lambda_L"] for r in curve], [r[key] for r in curve], label=key)
        sig = meta["resistance"]["sigma_aw"]
        ax.plot([r["lambda_L"] for r in sig], [r["sigma_aw"] for r in sig], "ko", label="used in the study")
        ref_sig = os.path.join(d, "reference_sigma_aw.csv")
        if os.path.exists(ref_sig):
            rs = read_csv(ref_sig)
            ax.plot([r["lambda_L"] for r in rs], [r["sigma_aw"] for r in rs], "rs", label="reference table")
        ax.set_xlabel("$\\lambda/L$")
        ax.set_ylabel("$\\sigma_{aw}$")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, outdir, "sigma_aw.png")


def by_motion(rows):
    groups = {}
    for r in rows:
        groups.setdefault(r["motion"], []).append(r)
    return [(m, groups[m]) for m in MOTIONS if m in groups]


def metric_panels(rows, xkey, xlabel, title, outdir, name, xfmt=None):
    fig, axs = plt.subplots(1, 3, figsize=(12, 3.8))
    for m, rs in by_motion(rows):
        rs = sorted(rs, key=lambda r: r[xkey])
        c, mk, ls = STYLE[m]
        x = [r[xkey] for r in rs]
        for ax, key, scale in zip(axs, ["KT_mean", "KQ_mean", "eta_mean"], [1, 10, 1]):
            ax.plot(x, [scale * r[key] for r in rs], color=c, marker=mk, ls=ls, label=m)
    for ax, lab in zip(axs, ["mean $K_T$", "mean $10K_Q$", "mean $\\eta$"]):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        if xfmt:
            ax.set_xticks(sorted({r[xkey] for r in rows}))
            ax.set_xticklabels([xfmt(v) for v in sorted({r[xkey] for r in rows})])
    axs[0].legend(fontsize=8)
    fig.suptitle(title)
    save(fig, outdir, name)


def fig_amplitudes(rows, h_ref, outdir):
    sel = [r for r in rows if abs(r["H_lambda"] - h_ref) < 1e-12]
    fig, axs = plt.subplots(1, 2, figsize=(9, 3.6))
    for m, rs in by_motion(sel):
        rs = sorted(rs, key=lambda r: r["lambda_L"])
        c, mk, ls = STYLE[m]
        x = [r["lambda_L"] for r in rs]
        axs[0].plot(x, [r["KT_amp_enc"] for r in rs], color=c, marker=mk, ls=ls, label=m)
        axs[1].plot(x, [10 * r["KQ_amp_enc"] for r in rs], color=c, marker=mk, ls=ls, label=m)
    axs[0].set_ylabel("$K_T$ amplitude at $\\omega_e$")
    axs[1].set_ylabel("$10K_Q$ amplitude at $\\omega_e$")
    for ax in axs:
        ax.set_xlabel("$\\lambda/L$")
        ax.grid(alpha=0.3)
    axs[0].legend(fontsize=8)
    fig.suptitle(f"Encounter-rate amplitudes, H/$\\lambda$ = {steepness_label(h_ref)}")
    save(fig, outdir, "amplitudes.png")


def fig_timeseries(d, rows, h_ref, outdir):
    lams = sorted({r["lambda_L"] for r in rows})
    lam = lams[len(lams) // 2]
    pick = [r for r in rows if r["lambda_L"] == lam and abs(r["H_lambda"] - h_ref) < 1e-12]
    pick = sorted(pick, key=lambda r: MOTIONS.index(r["motion"]) if r["motion"] in MOTIONS else 9)
    if not pick:
        return
    fig, axs = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    Te = 2 * math.pi / pick[0]["omega_e"]
    for r in pick:
        path = os.path.join(d, "timeseries", r["case"] + ".csv")
        if not os.path.exists(path):
            continue
        ts = read_csv(path)
        t = [s["t"] / Te for s in ts]
        c, _, ls = STYLE.get(r["motion"], ("gray", "", "-"))
        if r["motion"] == pick[-1]["motion"]:
            axs[0].plot(t, [s["zeta"] for s in ts], color="tab:cyan", label="wave at CG $\\zeta$ [m]")
            axs[0].plot(t, [s["z"] for s in ts], color="tab:blue", label="heave z [m]")
            axs[0].plot(t, [s["z_hub"] for s in ts], color="tab:green", ls="--", label="hub z [m]")
            ax2 = axs[0].twinx()
            ax2.plot(t, [math.degrees(s["theta"]) for s in ts], color="tab:orange", label="pitch [deg]")
            ax2.set_ylabel("pitch [deg]")
            ax2.legend(loc="lower right", fontsize=8)
        axs[1].plot(t, [s["KT"] for s in ts], color=c, ls=ls, lw=0.8, label=r["motion"])
        axs[2].plot(t, [10 * s["KQ"] for s in ts], color=c, ls=ls, lw=0.8, label=r["motion"])
    axs[0].legend(loc="upper right", fontsize=8)
    axs[0].set_ylabel("m")
    axs[1].set_ylabel("$K_T$")
    axs[2].set_ylabel("$10K_Q$")
    axs[2].set_xlabel("$t / T_e$")
    axs[1].legend(fontsize=8)
    for ax in axs:
        ax.grid(alpha=0.3)
    fig.suptitle(f"Time histories, $\\lambda/L$ = {lam:.2f}, H/$\\lambda$ = {steepness_label(h_ref)} "
                 f"(solver {pick[0]['solver']})")
    save(fig, outdir, "timeseries.png")


def fig_wake_field(d, meta, rows, outdir):
    """The hull's wake field over the disc, seen from behind, and the key blade's thrust over its
    last revolution against the blade's angle in the same convention (docs/conventions.md)."""
    w = meta.get("wake_field")
    if not w:
        return
    g = w["grid"]
    radii, deg = g["r_R"], g["theta_deg"]
    th = [math.radians(a) for a in deg] + [math.radians(deg[0]) + 2 * math.pi]  # closed circle
    ux = [row + row[:1] for row in g["ux_V"]]
    # Seen from behind looking forward: starboard (theta = 90 deg) to the right, the top up.
    X = [[r * math.sin(t) for t in th] for r in radii]
    Y = [[r * math.cos(t) for t in th] for r in radii]
    # The key blade's thrust, where the solver has blades (the time-domain lattice).
    last, r0 = [], None
    pick = [r for r in rows if r["motion"] == "none"] or rows
    if pick:
        r0 = pick[0]
        path = os.path.join(d, "timeseries", r0["case"] + ".csv")
        if os.path.exists(path):
            ts = read_csv(path)
            if ts and "T_blade_1" in ts[0]:
                t_end = ts[-1]["t"]
                last = [s for s in ts if s["t"] >= t_end - 1.0 / r0["n"]]
    fig, axs = plt.subplots(1, 2 if last else 1, figsize=(11, 4.8) if last else (6, 4.8), squeeze=False)
    ax = axs[0][0]
    if len(radii) > 1:
        cs = ax.contourf(X, Y, ux, levels=16, cmap="viridis")
        fig.colorbar(cs, ax=ax, label="$u_x/V$ (axial, aft)")
    # In-plane arrows: v = u_t e_t + u_r e_r; in the picture, right = -y (starboard), up = z.
    qx, qy, qu, qv = [], [], [], []
    for i, r in enumerate(radii):
        for k, t in enumerate(th[:-1]):
            ut, ur = g["ut_V"][i][k], g["ur_V"][i][k]
            vy = -ut * math.cos(t) - ur * math.sin(t)
            vz = -ut * math.sin(t) + ur * math.cos(t)
            qx.append(r * math.sin(t))
            qy.append(r * math.cos(t))
            qu.append(-vy)
            qv.append(vz)
    if any(abs(u) + abs(v) > 0 for u, v in zip(qu, qv)):
        ax.quiver(qx, qy, qu, qv, scale=2.0, width=0.003, color="w")
    hub = w.get("hub_ratio", 0)
    for rr, ls in ((1.0, "-"), (hub, "--")):
        ax.plot([rr * math.sin(t) for t in th], [rr * math.cos(t) for t in th], "k", ls=ls, lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlabel("port  <-  r/R  ->  starboard   (seen from behind, looking forward)")
    ax.set_ylabel("r/R, up")
    ax.set_title(f"Wake field (disc mean $u_x/V$ = {w['disc_mean_ux_V']:.3f}, scaled to {w['scaling']})", fontsize=9)
    if last:
        ax = axs[0][1]
        ang = [(360.0 * r0["n"] * s["t"] - 90.0) % 360.0 for s in last]
        order = sorted(range(len(ang)), key=lambda i: ang[i])
        ax.plot([ang[i] for i in order], [last[i]["T_blade_1"] for i in order], "k.-", ms=3, lw=0.8)
        ax.set_xlabel("key blade's angle theta [deg] (0 top, 90 starboard)")
        ax.set_ylabel("thrust of blade 1 [N]")
        ax.set_xticks(range(0, 361, 90))
        ax.set_title(f"Blade 1 over the last revolution, case {r0['case']}", fontsize=9)
        ax.grid(alpha=0.3)
    save(fig, outdir, "wake_field.png")


def main(d):
    outdir = os.path.join(d, "figures")
    os.makedirs(outdir, exist_ok=True)
    with open(os.path.join(d, "summary.json")) as f:
        meta = json.load(f)["inputs"]
    rows = read_csv(os.path.join(d, "summary.csv"))
    hs = sorted({r["H_lambda"] for r in rows})
    h_ref = min(hs, key=lambda h: abs(h - 1 / 60))
    fig_openwater(d, outdir, meta)
    fig_motions(d, meta, outdir)
    metric_panels([r for r in rows if abs(r["H_lambda"] - h_ref) < 1e-12], "lambda_L",
                  "$\\lambda/L$", f"Mean propeller loading versus wave length, H/$\\lambda$ = "
                  f"{steepness_label(h_ref)}", outdir, "kt_vs_lambda.png")
    lams = sorted({r["lambda_L"] for r in rows})
    lam = lams[len(lams) // 2]
    if len(hs) > 1:
        metric_panels([r for r in rows if r["lambda_L"] == lam], "H_lambda", "H/$\\lambda$",
                      f"Mean propeller loading versus steepness, $\\lambda/L$ = {lam:.2f}", outdir,
                      "kt_vs_steepness.png", xfmt=steepness_label)
    fig_amplitudes(rows, h_ref, outdir)
    fig_timeseries(d, rows, h_ref, outdir)
    fig_wake_field(d, meta, rows, outdir)


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(sys.argv) == 2 else 2)
    main(sys.argv[1])
