#!/usr/bin/python3
"""The paper's Figure 11 analogue: head CG accelerations (x, z in the head frame) of the base model
(passive solid muscles) and the revised model (Hill muscles), plus the head-T1 angle and the
retraction on the Stemper 2004 corridors (the head accelerations have no corridor in our data:
Stemper 2004 as digitised by SAFER gives segmental angles, head-T1 angle and retraction only).

usage: plot_base_vs_revised.py OUT.png DIR LABEL [DIR LABEL ...]
       plot_base_vs_revised.py --update-reference BASE_DIR [REFERENCE.json]
DIR: a `necksim run --out DIR` folder (channels.csv, ratings.csv).
--update-reference writes tests/validation/data/base_model_reference.json from the base-model run
in BASE_DIR (peaks over t >= 0 and the mean ISO/TS 18571 overall rating, with the tolerances of
the revised model's stemper_reference.json)."""
import csv
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

ROOT = __file__.rsplit("/tools/", 1)[0]
CORR = ROOT + "/data/corridors/stemper2004-1.8ms/1.8ms.csv"
PANELS = [("head_ax", None, "head CG x acceleration, head frame (m/s$^2$)", 1.0),
          ("head_az", None, "head CG z acceleration, head frame (m/s$^2$)", 1.0),
          ("head_t1_angle", 10, "head-T1 angle, extension + (deg)", 1.0),
          ("head_t1_retraction", 12, "head-T1 retraction (mm)", 1000.0)]
TOL = {"head_t1_angle": 1.0, "head_t1_retraction": 0.003, "c2c3": 0.5, "c4c5": 0.5, "c6c7": 0.5,
       "head_ax": 3.0, "head_az": 3.0, "upper_neck_my": 1.0}


def read_channels(d):
    rows = list(csv.reader(open(d + "/channels.csv")))
    a = np.array(rows[2:], float)
    return {n: a[:, i] for i, n in enumerate(rows[0])}


def read_ratings(d):
    try:
        return list(csv.DictReader(open(d + "/ratings.csv")))
    except OSError:
        return []


def mean_overall(d):
    """The run's mean ISO/TS 18571 overall rating (summary.json; else the mean of ratings.csv)."""
    try:
        return float(json.load(open(d + "/summary.json"))["ratings"][0]["mean_overall"])
    except (OSError, KeyError, IndexError, ValueError):
        v = [float(r["overall"]) for r in read_ratings(d)]
        return sum(v) / len(v) if v else float("nan")


def read_corridors():
    rows = list(csv.reader(open(CORR), delimiter=";"))[4:]
    return list(zip(*[[float(x) if x else np.nan for x in r] for r in rows]))


def plot(out, runs):
    cols = read_corridors()
    fig, axs = plt.subplots(2, 2, figsize=(12, 8))
    for ax, (name, c, label, scale) in zip(axs.flat, PANELS):
        if c is not None:
            x, y = np.array(cols[c]), np.array(cols[c + 1])
            ok = ~np.isnan(x)
            ax.fill(x[ok], y[ok], color="0.85", label="Stemper 2004 corridor")
        for d, lab in runs:
            ch = read_channels(d)
            ax.plot(ch["time"] * 1000, ch[name] * scale, label=lab)
        ax.set_title(label, fontsize=10)
        ax.set_xlim(0, 250)
        ax.set_xlabel("time (ms)")
        ax.grid(alpha=0.3)
    axs.flat[0].legend(fontsize=8)
    fig.suptitle("Base model (passive solid muscles) vs revised model (Hill muscles), Stemper 2004 1.8 m/s T1 pulse")
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    for d, lab in runs:
        ch = read_channels(d)
        t = ch["time"]
        pos = t >= 0
        s = f"{lab}: mean ISO/TS 18571 overall {mean_overall(d):.3f}"
        for n in ("head_ax", "head_az"):
            v = ch[n][pos]
            s += f"; {n} max {v.max():.1f} at {1000 * t[pos][v.argmax()]:.1f} ms, min {v.min():.1f} at {1000 * t[pos][v.argmin()]:.1f} ms"
        print(s)


def update_reference(d, path):
    ch = read_channels(d)
    t = ch["time"]
    pos = t >= 0
    ref = {"scenario": "scenarios/rear-stemper-1.8-base.toml",
           "generated_by": "tools/plots/plot_base_vs_revised.py --update-reference (from a necksim run --out folder)",
           "peaks": {}}
    for n, tol in TOL.items():
        v = ch[n][pos]
        k = int(np.argmax(np.abs(v)))
        ref["peaks"][n] = {"value": float(v[k]), "time": float(t[pos][k]), "tolerance": tol, "time_tolerance": 0.005}
    ref["mean_overall"] = mean_overall(d)
    ref["mean_overall_tolerance"] = 0.02
    with open(path, "w") as f:
        json.dump(ref, f, indent=2)
        f.write("\n")
    print("wrote", path)


def main():
    a = sys.argv[1:]
    if a and a[0] == "--update-reference":
        update_reference(a[1], a[2] if len(a) > 2 else ROOT + "/tests/validation/data/base_model_reference.json")
        return
    if len(a) < 3 or len(a) % 2 == 0:
        sys.exit(__doc__)
    plot(a[0], [(a[k], a[k + 1]) for k in range(1, len(a), 2)])


if __name__ == "__main__":
    main()
