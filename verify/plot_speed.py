#!/usr/bin/python3
"""The speed figure: the benchmarks' CSV files drawn in one picture (verify/figures/speed.png).

usage: /usr/bin/python3 verify/plot_speed.py [--peers CSV ...] [--scaling CSV] [--sparse CSV] [--out PNG]

  --peers    one or more tables written by verify/bench_peers.sh (WORK/peers_N_NSTEPS.csv): the
             particle-steps/s of each code on the peers' settling scene; one point per code and size
  --scaling  the table of verify/bench_scaling.sh (WORK/scaling.csv): Cascade's particle-steps/s
             against the number of spheres in a settled bed, with the target band (the fastest rate
             within 1.3 times the slowest)
  --sparse   the table of verify/bench_sparse.py --csv: each impact's loop time in Cascade and LAMMPS
  --out      default verify/figures/speed.png

Each panel is drawn only when its table is given. Every number comes from the files; the figure
says on which dates they were measured.
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {
    "cascade": "Cascade (full ledger)",
    "cascade_no_ledger": "Cascade, bookkeeping compiled out",
    "liggghts_cdt": "LIGGGHTS 3.8, cdt rolling",
    "liggghts": "LIGGGHTS 3.8, epsd2 rolling",
    "lammps": "LAMMPS 2021",
    "yade": "Yade",
}


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def peers_panel(ax, paths):
    codes = {}
    dates = set()
    for path in paths:
        for r in rows(path):
            codes.setdefault(r["code"], []).append((int(r["particles"]), float(r["particle_steps_per_s"])))
            dates.add(r["date"])
    for code, points in codes.items():
        points.sort()
        ax.plot([p[0] for p in points], [p[1] for p in points], "o-", label=LABELS.get(code, code))
    # the targets, drawn from LIGGGHTS cdt's and LAMMPS's rates
    # the two targets' labels one above and one below their marks, since they may nearly coincide
    for code, factor, side in (("liggghts_cdt", 2.0, "bottom"), ("lammps", 2.5, "top")):
        if code in codes:
            points = sorted(codes[code])
            ax.plot([p[0] for p in points], [factor * p[1] for p in points], ":", marker="_", markersize=22,
                    color="grey")
            ax.annotate("  target: %.1f x %s" % (factor, LABELS[code].split(",")[0]),
                        (points[-1][0], factor * points[-1][1]), fontsize=7, color="grey", ha="left", va=side)
    ax.set_xscale("log")
    ax.set_ylim(0, 1.15 * ax.get_ylim()[1])
    ax.set_xlabel("spheres")
    ax.set_ylabel("particle-steps / s (one core)")
    ax.set_title("Peers' settling scene (%s)" % ", ".join(sorted(dates)), fontsize=9)
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(alpha=0.3)


def scaling_panel(ax, path):
    data = sorted((int(r["particles"]), float(r["particle_steps_per_s"]), r["date"]) for r in rows(path))
    n = [d[0] for d in data]
    rate = [d[1] for d in data]
    ax.plot(n, rate, "o-", color="C0", label="Cascade, settled bed")
    top = max(rate)
    ax.axhspan(top / 1.3, top, color="C2", alpha=0.15, label="target: within 1.3 x of the fastest")
    ax.set_xscale("log")
    ax.set_ylim(0, 1.1 * top)
    ax.set_xlabel("spheres")
    ax.set_ylabel("particle-steps / s")
    ax.set_title("Cost against size: fastest / slowest = %.2f (%s)" % (top / min(rate), data[0][2]), fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)


def sparse_panel(ax, path):
    data = rows(path)
    x = range(len(data))
    cascade = [1e3 * float(r["cascade_loop_s"]) for r in data]
    lammps = [1e3 * float(r["lammps_loop_s"]) for r in data]
    ax.bar([i - 0.2 for i in x], cascade, 0.4, label="Cascade")
    ax.bar([i + 0.2 for i in x], lammps, 0.4, label="LAMMPS 2021")
    ax.set_xticks(list(x))
    ax.set_xticklabels(["%s\n%.2f" % (r["scene"], c / m) for r, c, m in zip(data, cascade, lammps)], fontsize=8)
    ax.set_ylabel("time-step loop [ms]")
    ax.set_title("Sparse impacts, 1 024 copies, dt %.3g s (ratio under each)" % float(data[0]["dt_s"]), fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, axis="y")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--peers", nargs="*", default=[])
    ap.add_argument("--scaling")
    ap.add_argument("--sparse")
    ap.add_argument("--out", default=os.path.join(here, "figures", "speed.png"))
    a = ap.parse_args()
    panels = [p for p in (("peers", a.peers), ("scaling", a.scaling), ("sparse", a.sparse)) if p[1]]
    if not panels:
        ap.error("give at least one of --peers, --scaling, --sparse")
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.2), squeeze=False)
    for ax, (kind, value) in zip(axes[0], panels):
        {"peers": peers_panel, "scaling": scaling_panel, "sparse": sparse_panel}[kind](ax, value)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    fig.savefig(a.out, dpi=130)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
