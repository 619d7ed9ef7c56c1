#!/usr/bin/python3
"""Fluidization start-up: pressure drop against gas velocity, the energy the gas gives the
particles, the gas's energy budget, and the porosity.

usage: /usr/bin/python3 paper-figures/fluidization.py RUN_DIR [OUT.png]
Reads RUN_DIR/summary.json (results.pressure_drop_history, the minimum fluidization
velocities), RUN_DIR/gas.csv, and, if the run had --snapshot-interval, the gas fields listed in
RUN_DIR/gas.pvd. Make the run with e.g.
`build/cascade run fluidization --output-interval 0.005 --snapshot-interval 0.25 --out runs/fluidization`
(the teaching bed, 1 000 spheres: about 11 minutes). Writes OUT.png (default RUN_DIR/fluidization.png).
(a) Pressure drop (less the gas's own head) against superficial velocity on the rising and the
falling branch, with the buoyant bed weight per area and the minimum fluidization velocities.
(b) Power the gas gives the particles through drag and through the pressure-gradient force,
against superficial velocity. (c) The gas energy budget over time [J]. (d) Porosity of the gas
cells (averaged over the depth) at the snapshot times.
"""
import json
import os
import sys
import xml.etree.ElementTree as ElementTree

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from figure_common import finish, read_csv_table, run_dir_arguments  # noqa: E402


def read_vti(path):
    """Cell porosity of a Cascade gas snapshot as an array [z, y, x], and the cell sizes."""
    root = ElementTree.parse(path).getroot()
    image = root.find("ImageData")
    extent = [int(v) for v in image.attrib["WholeExtent"].split()]
    spacing = [float(v) for v in image.attrib["Spacing"].split()]
    n = (extent[1], extent[3], extent[5])
    for d in root.iter("DataArray"):
        if d.attrib["Name"] == "porosity":
            return np.array(d.text.split(), dtype=float).reshape(n[2], n[1], n[0]), spacing
    raise ValueError(f"{path}: no porosity")


def main():
    run, out = run_dir_arguments(__doc__, "fluidization.png")
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    r = summary["results"]
    if "pressure_drop_history" not in r:
        sys.exit("summary.json has no results.pressure_drop_history: run the fluidization case")
    h = r["pressure_drop_history"]
    t, u, dp = (np.array(h[k]) for k in ("time", "superficial_velocity", "pressure_drop"))
    gas = read_csv_table(os.path.join(run, "gas.csv"))
    snapshots = []
    pvd = os.path.join(run, "gas.pvd")
    if os.path.exists(pvd):
        snapshots = [(float(e.attrib["timestep"]), os.path.join(run, e.attrib["file"]))
                     for e in ElementTree.parse(pvd).iter("DataSet")]
    fig = plt.figure(figsize=(15, 10))
    grid = fig.add_gridspec(2, 3)
    a = fig.add_subplot(grid[0, 0])
    p = summary["parameters"]
    rising = np.zeros(len(t), dtype=bool)
    if len(t):
        peak = np.argmax(u)
        rising[: peak + 1] = True
    a.plot(u[rising], dp[rising], ".", ms=2, color="tab:blue", label="rising")
    a.plot(u[~rising], dp[~rising], ".", ms=2, color="tab:red", label="falling")
    a.axhline(r["bed_weight_per_area"], color="k", ls="--", label="buoyant bed weight / area")
    if r.get("pressure_drop_plateau") is not None:
        a.axhline(r["pressure_drop_plateau"], color="tab:orange", ls="-", lw=1,
                  label=f"plateau (steady): {r['pressure_drop_plateau']:.4g} Pa")
    marks = [("rising", r["minimum_fluidization_velocity"].get("rising"), "tab:blue"),
             ("falling", r["minimum_fluidization_velocity"].get("falling"), "tab:red"),
             ("drag at settled ε", r.get("minimum_fluidization_velocity_implied"), "tab:green"),
             ("Ergun", r.get("minimum_fluidization_velocity_ergun"), "tab:purple"),
             ("Wen & Yu", r.get("minimum_fluidization_velocity_wen_yu"), "tab:gray")]
    for label, value, colour in marks:
        if value:
            a.axvline(value, color=colour, ls=":", label=f"U_mf {label}: {value:.3g} m/s")
    a.set_xlabel("superficial velocity U [m/s]")
    a.set_ylabel("frictional pressure drop [Pa]")
    a.legend(fontsize=7)
    a.set_title("(a) pressure drop")
    b = fig.add_subplot(grid[0, 1])
    after = gas["time"] > p.get("settle-time", 0)  # the settling's dissipation is not the gas's doing
    for key, label in [("rate_work_drag", "drag: d(work_drag)/dt"),
                       ("rate_work_pressure_gradient", "pressure gradient: d(work_pressure_gradient)/dt"),
                       ("rate_particle_dissipation", "contact dissipation rate")]:
        b.plot(gas["superficial_velocity"][after], gas[key][after], ".", ms=3, label=label)
    b.set_xlabel("superficial velocity U [m/s]")
    b.set_ylabel("power [W]")
    b.legend(fontsize=7)
    b.set_title("(b) energy the gas gives the particles")
    c = fig.add_subplot(grid[0, 2])
    for key, label in [("pumping", "pumping (p U A at the distributor)"), ("drag_power", "drag on the gas"),
                       ("slip_dissipation", "interphase slip"), ("work_drag", "drag work on the particles"),
                       ("work_pressure_gradient", "pressure-gradient work on the particles"),
                       ("viscous_dissipation", "viscous dissipation"), ("gas_work_gravity", "gravity on the gas"),
                       ("work_boundary_reaction", "distributor's work on the reaction it carries"),
                       ("numerical_advection", "numerical: advection"), ("numerical_pressure", "numerical: pressure"),
                       ("numerical_pressure_gradient_force", "numerical: f_pg interpolation and deposition"),
                       ("two_phase_residual", "two-phase closure residual (round-off)")]:
        if key in gas:
            c.plot(gas["time"], gas[key], "--" if key.startswith("numerical") else "-", label=label)
    c.set_xlabel("time [s]")
    c.set_ylabel("cumulative [J]")
    c.legend(fontsize=7)
    c.set_title("(c) the gas and two-phase energy budget")
    d = fig.add_subplot(grid[1, :])
    if snapshots:
        picks = snapshots if len(snapshots) <= 8 else [snapshots[k] for k in np.linspace(0, len(snapshots) - 1, 8).astype(int)]
        fields = [read_vti(f) for _, f in picks]
        # the snapshots side by side, each an x-z map averaged over y, one blank column between
        eps = np.hstack([np.hstack([field.mean(axis=1), np.full((field.shape[0], 1), np.nan)]) for field, _ in fields])
        hz = fields[0][1][2]
        mesh = d.imshow(eps, origin="lower", cmap="viridis_r", vmin=0.35, vmax=1.0, aspect="auto",
                        extent=(0, eps.shape[1], 0, eps.shape[0] * hz * 1e3))
        d.set_xticks([(k + 0.5) * (fields[0][0].shape[2] + 1) for k in range(len(picks))])
        d.set_xticklabels([f"t = {time:.2f} s" for time, _ in picks])
        d.set_ylabel("height [mm]")
        fig.colorbar(mesh, ax=d, label="porosity ε (mean over the depth)")
        d.set_title("(d) porosity of the gas cells")
    else:
        d.text(0.5, 0.5, "no gas snapshots: run with --snapshot-interval", ha="center", transform=d.transAxes)
        d.set_axis_off()
    fig.suptitle(f"Fluidization start-up: {summary['particles']} spheres, bed {1e3 * p['bed-width']:g} x "
                 f"{1e3 * p['bed-depth']:g} mm, air rho_f = {p['gas-density']:g} kg/m3, mu_f = {p['gas-viscosity']:g} Pa s")
    finish(fig, run, out, dpi=120)


if __name__ == "__main__":
    main()
