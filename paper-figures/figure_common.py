"""Shared helpers of the figure scripts: find the cascade binary, run it, read its JSON.

Each script takes --cascade (default: build/cascade next to this folder) and --out (default:
build/figures); it runs what it needs and writes PNGs there. Run them with /usr/bin/python3
(Debian's python3-matplotlib and python3-numpy).
"""
import argparse
import json
import xml.etree.ElementTree as ElementTree
import os
import subprocess
import sys
import tempfile

import matplotlib
import numpy as np

matplotlib.use("Agg")

# The dissipation mechanisms, as named in the ledger and in the snapshots' arrays.
MECHANISMS = ["normal_damping", "tangential_damping", "sliding_friction", "rolling_friction", "contact_release"]

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def arguments(description):
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--cascade", default=os.path.join(ROOT, "build", "cascade"), help="the cascade binary")
    p.add_argument("--out", default=os.path.join(ROOT, "build", "figures"), help="folder for the PNGs")
    a = p.parse_args()
    if not os.path.exists(a.cascade):
        sys.exit(f"{a.cascade} not found: build Cascade first (see README.md) or give --cascade")
    os.makedirs(a.out, exist_ok=True)
    return a


def run_case(cascade, case, *options):
    """Run `cascade run CASE OPTIONS` into a scratch folder; return its summary.json."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "run")
        cmd = [cascade, "run", case, *map(str, options), "--out", out, "--quiet"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr.strip()}")
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f)


def run_verify(cascade, only):
    """Run `cascade verify --only ONLY` and return the report's entries (pass or fail)."""
    with tempfile.TemporaryDirectory() as d:
        report = os.path.join(d, "report.json")
        r = subprocess.run([cascade, "verify", "--only", only, "--report", report], capture_output=True, text=True)
        if not os.path.exists(report):
            sys.exit(f"cascade verify --only {only} wrote no report: {r.stderr.strip()}")
        with open(report) as f:
            data = json.load(f)
        return data["checks"] if isinstance(data, dict) and "checks" in data else data


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.savefig(path, dpi=130, bbox_inches="tight")
    print(path)


def read_vtp(path):
    """The arrays of a Cascade .vtp snapshot by name (vectors as N x 3)."""
    arrays = {}
    for d in ElementTree.parse(path).iter("DataArray"):
        values = np.array(d.text.split(), dtype=float)
        components = int(d.attrib.get("NumberOfComponents", "1"))
        arrays[d.attrib["Name"]] = values.reshape(-1, components) if components > 1 else values
    return arrays


def read_csv_table(path):
    """A Cascade CSV file (header line, numbers) as a dict of numpy columns by name."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(names)}


def parameters_caption(run):
    """The caption line of a run's figure: the material and size it used, and that these are this
    project's parameters, not the paper's (Hou, Kuang & Yu 2017 do not give theirs)."""
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    p = summary["parameters"]
    try:
        text = (f"{summary['particles']} spheres, d = {1e3 * p['diameter']:g} mm ({p.get('size-distribution', 'mono')}), "
                f"rho = {p['density']:g} kg/m3, E = {p['youngs-modulus']:g} Pa, nu = {p['poisson-ratio']:g}, "
                f"mu_s = {p['sliding-friction']:g}, mu_r = {1e3 * p['rolling-friction']:g} mm, "
                f"c_n = {p['normal-damping']:g}, c_t = {p['tangential-damping']:g}, dt = {p['dt']:.3g} s")
    except KeyError:
        text = f"{summary['particles']} particles, case {summary['case']}"
    return (text + f". This project's parameters (defaults in cases/case_options.hpp; mu_r = 0.005 d is an "
            "assumption): Hou, Kuang & Yu (2017) do not give theirs.")


def add_caption(fig, run, fontsize=7):
    """Put parameters_caption(run) under the figure; call before tight_layout(rect=(0, 0.04, 1, 1))."""
    fig.text(0.5, 0.005, parameters_caption(run), ha="center", va="bottom", fontsize=fontsize, wrap=True)


def run_dir_arguments(doc, default_name):
    """(RUN_DIR, OUT.png) of a script that reads a run's files: usage is the script's docstring."""
    if len(sys.argv) < 2:
        sys.exit(doc)
    run = sys.argv[1]
    return run, sys.argv[2] if len(sys.argv) > 2 else os.path.join(run, default_name)


def finish(fig, run, out, dpi=130):
    """Caption with the run's parameters, layout, save, and print the file's name."""
    add_caption(fig, run)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    fig.savefig(out, dpi=dpi)
    print(out)
