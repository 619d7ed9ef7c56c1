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
