"""Shared helpers of the figure scripts: find the cascade binary, run it, read its JSON.

Each script takes --cascade (default: build/cascade next to this folder) and --out (default:
build/figures); it runs what it needs and writes PNGs there. Run them with /usr/bin/python3
(Debian's python3-matplotlib and python3-numpy).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")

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
