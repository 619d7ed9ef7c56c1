#!/usr/bin/python3
"""Space-time map of the dissipation rate against height (issue 4, figure 3).

usage: /usr/bin/python3 paper-figures/dissipation_map.py RUN_DIR [OUT.png]
Reads the ParaView snapshots of a settling run with a short --snapshot-interval (e.g.
`build/cascade run settling --snapshot-interval 0.005 --out runs/settling-map`, 1 000 spheres:
about a minute) and draws the dissipation rate per unit volume [W/m³] against time and height: for
each pair of consecutive snapshots, the growth of each particle's accumulated dissipation (its
share of its contacts; core/ledger.hpp, ParticleDissipation) over the interval, placed at the
particle's mean height, binned in layers of one diameter and divided by the layer's volume (box
area × thickness). Also the same for normal damping and sliding alone. Writes OUT.png (default
RUN_DIR/dissipation_map.png). The attribution is at the particles, not at the contact points:
a contact's dissipation is placed at its two particles' centres, half a diameter away at most.
"""
import json
import os
import sys
import xml.etree.ElementTree as ElementTree

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

from figure_common import MECHANISMS, read_vtp  # noqa: E402




def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(run, "dissipation_map.png")
    with open(os.path.join(run, "summary.json")) as f:
        params = json.load(f)["parameters"]
    area = params["box-x"] * params["box-y"]
    entries = list(ElementTree.parse(os.path.join(run, "particles.pvd")).iter("DataSet"))
    if len(entries) < 3:
        sys.exit("fewer than three snapshots: use a shorter --snapshot-interval")
    snaps = [(float(e.attrib["timestep"]), read_vtp(os.path.join(run, e.attrib["file"]))) for e in entries]
    d = 2 * snaps[0][1]["radius"].max()
    top = max(s["position"][:, 2].max() for _, s in snaps[1:])
    bins = np.arange(0, min(top, params["box-z"]) + d, d)
    panels = [("all mechanisms", MECHANISMS), ("normal damping", ["normal_damping"]), ("sliding friction", ["sliding_friction"])]
    fig, axes = plt.subplots(1, 3, figsize=(14, 5), sharey=True)
    any_rate = np.zeros(len(bins) - 1, dtype=bool)
    for ax, (title, mechs) in zip(axes, panels):
        rows, times = [], []
        for (t0, a), (t1, b) in zip(snaps[:-1], snaps[1:]):
            grown = sum(b["dissipation_" + m] - a["dissipation_" + m] for m in mechs)
            z = 0.5 * (a["position"][:, 2] + b["position"][:, 2])
            per_layer, _ = np.histogram(z, bins=bins, weights=grown)
            rows.append(per_layer / (t1 - t0) / (area * d))
            times.append(t0)
        times.append(snaps[-1][0])
        rate = np.array(rows).T
        any_rate |= (rate > 0).any(axis=1)
        positive = rate[rate > 0]
        if positive.size == 0:
            continue
        norm = LogNorm(vmin=max(positive.max() * 1e-6, positive.min()), vmax=positive.max())
        mesh = ax.pcolormesh(times, bins * 1e3, np.where(rate > 0, rate, np.nan), norm=norm, cmap="magma", shading="flat")
        ax.set_title(title)
        ax.set_xlabel("time [s]")
        fig.colorbar(mesh, ax=ax, label="dissipation rate [W/m³]")
    axes[0].set_ylabel("height [mm]")
    axes[0].set_ylim(0, 1e3 * (bins[np.nonzero(any_rate)[0].max() + 1] + d) if any_rate.any() else None)
    fig.suptitle("Where and when energy is dissipated (layers of one diameter)")
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    print(out)


if __name__ == "__main__":
    main()
