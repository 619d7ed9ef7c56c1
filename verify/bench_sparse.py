#!/usr/bin/python3
"""Sparse scenes: Cascade's time-step loop against LAMMPS's on the same impacts at the same dt.

usage: /usr/bin/python3 verify/bench_sparse.py CASCADE [--runs R] [--scenes elastic,damped,oblique] [--csv PATH]

Each scene is bench_accuracy.py's (1 024 independent copies of an impact in one run, `cascade run
impact --copies`, and the same layout in a LAMMPS data file, the same law on both sides), run at
Cascade's default dt for the head-on impact of two spheres (t_c/50 at the impact speed), which both
codes then use. The codes take turns, each pinned to CPU 0; the time is each code's own loop time
(summary.json loop_time_s; LAMMPS's "Loop time of"), start-up excluded. Prints, per scene, the
median loop time of each code over R runs [ms], every run's time, and Cascade's median over
LAMMPS's (below 1: Cascade's loop is faster); with --csv, the same table as CSV (verify/plot_speed.py
draws it). Time: about 1 min with the default 9 runs.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_accuracy as accuracy  # noqa: E402  (the scenes and both codes' runs)


def default_dt(cascade, work):
    """Cascade's default dt for the head-on impact of two spheres [s]."""
    out = os.path.join(work, "probe")
    subprocess.run([cascade, "run", "impact", "--target", "sphere", "--copies", "1", "--quiet", "--overwrite",
                    "--out", out], check=True, stdout=subprocess.DEVNULL)
    return json.load(open(os.path.join(out, "summary.json")))["time_step"]["default_dt"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cascade")
    ap.add_argument("--runs", type=int, default=9)
    ap.add_argument("--scenes", default="elastic,damped,oblique")
    ap.add_argument("--csv", help="write scene, steps, dt and both median loop times [s] here")
    a = ap.parse_args()
    if not shutil.which("lmp"):
        sys.exit("bench_sparse: needs LAMMPS (apt-get install lammps)")
    scenes = a.scenes.split(",")
    for scene in scenes:
        if scene not in accuracy.SCENES:
            sys.exit("bench_sparse: unknown scene %r (one of %s)" % (scene, ", ".join(accuracy.SCENES)))
    cascade = os.path.realpath(a.cascade)
    work = tempfile.mkdtemp(prefix="cascade-sparse-")
    dt = default_dt(cascade, work)
    print("dt = %r s for every scene and both codes; %d copies per run; %d runs each" % (dt, accuracy.COPIES, a.runs))
    print("%-8s %6s %14s %14s %10s" % ("scene", "steps", "Cascade [ms]", "LAMMPS [ms]", "ratio"))
    rows = []
    for scene in scenes:
        loops = {"cascade": [], "lammps": []}
        steps = 0
        for _ in range(a.runs):  # the codes take turns
            result, failure, steps = accuracy.run_cascade_impact(cascade, scene, dt, work)
            if result is None:
                sys.exit("bench_sparse: Cascade's %s run failed: %s" % (scene, failure))
            loops["cascade"].append(result[1])
            result, failure = accuracy.run_lammps_impact(scene, dt, steps, work)
            if result is None:
                sys.exit("bench_sparse: LAMMPS's %s run failed: %s" % (scene, failure))
            loops["lammps"].append(result[1])
        c, m = statistics.median(loops["cascade"]), statistics.median(loops["lammps"])
        print("%-8s %6d %14.2f %14.2f %10.3f" % (scene, steps, 1e3 * c, 1e3 * m, c / m))
        rows.append("%s,%d,%r,%d,%r,%r" % (scene, steps, dt, a.runs, c, m))
        for code, values in loops.items():
            print("         %-8s runs [ms]: %s" % (code, " ".join("%.2f" % (1e3 * x) for x in values)))
    shutil.rmtree(work, ignore_errors=True)
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("scene,steps,dt_s,runs,cascade_loop_s,lammps_loop_s\n" + "\n".join(rows) + "\n")
        print("(written to %s)" % a.csv)


if __name__ == "__main__":
    main()
