"""The stocks of an exported scene run in LAMMPS against Cascade's run of the same case.

usage: /usr/bin/python3 paper-figures/compare_lammps.py DIR
DIR is the folder of `cascade export lammps`, after `cascade compare lammps DIR` wrote
DIR/compare.csv. Draws DIR/compare.png: each shared stock [J] against time [s] for both codes
(top) and LAMMPS minus Cascade (bottom).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    folder = sys.argv[1]
    rows = list(csv.DictReader(open(os.path.join(folder, "compare.csv"))))
    stocks = [k[: -len("_cascade")] for k in rows[0] if k.endswith("_cascade")]
    t = [float(r["time"]) for r in rows]
    fig, axes = plt.subplots(2, len(stocks), figsize=(4.5 * len(stocks), 6.5), squeeze=False)
    for c, name in enumerate(stocks):
        top, bottom = axes[0][c], axes[1][c]
        top.plot(t, [float(r[name + "_cascade"]) for r in rows], "-", label="Cascade")
        top.plot(t, [float(r[name + "_lammps"]) for r in rows], "--", label="LAMMPS")
        top.set_title(name.replace("_", " "), fontsize=10)
        top.set_ylabel("energy [J]")
        top.legend(fontsize=8)
        bottom.plot(t, [float(r[name + "_difference"]) for r in rows], "-", color="tab:red")
        bottom.set_xlabel("time [s]")
        bottom.set_ylabel("LAMMPS - Cascade [J]")
        for ax in (top, bottom):
            ax.grid(True, alpha=0.3)
    fig.suptitle("Exported scene: the stocks both codes report (%s)" % os.path.basename(os.path.abspath(folder)))
    fig.tight_layout()
    out = os.path.join(folder, "compare.png")
    fig.savefig(out, dpi=110)
    print("wrote " + out)


if __name__ == "__main__":
    main()
