#!/usr/bin/python3
"""Oblique impacts with every tangential law: rebound against incidence, and the energy each law creates.

usage: /usr/bin/python3 paper-figures/tangential_laws.py [--cascade build/cascade] [--out build/figures] [--settling]
The Al2O3 sphere of Kharaz, Gorham & Salman (2001) (R = 2.5 mm, 3.9 m/s, μ_s = 0.092, elastic) hits
a wall and an equal sphere at 2-85°, once per law (`--tangential-law` table1, linear_history,
mindlin, mindlin_rescale; core/README.md, other tangential laws), at the default dt, dt/2 and dt/4.
linear_history gets k = 8 G* a at the head-on impact's largest overlap, the Mindlin stiffness there.
Draws (a) the tangential restitution of the centre, (b) the rebound spin, (c) the contact point's
rebound angle, on the wall, with two measured values of Kharaz et al. (read off their figure, about
0.67 at 9.5° and 0.60 at 20°), and (d) work_tangential_law, the energy the law itself creates (+) or
destroys (-), over the impact's kinetic energy, extrapolated to dt -> 0 (it is first order in dt: the
return map's overshoot), on the wall and on the sphere. Writes tangential_laws.png and tangential_laws.csv (every
run) and prints the energy-creation table in Markdown. ~30 s.
With --settling it also runs the settling teaching run (`cascade run settling`) with each law at the
default dt and at dt/2 and adds its row to the table (~6 min).
"""
import csv
import math
import os
import sys

import matplotlib.pyplot as plt
import numpy as np

from figure_common import arguments, run_case, save

LAWS = ["table1", "linear_history", "mindlin", "mindlin_rescale"]
ANGLES = [2, 5, 9.5, 15, 20, 25, 30, 35, 40, 50, 60, 70, 85]
KHARAZ = [(9.5, 0.67), (20.0, 0.60)]  # tangential restitution, read off Kharaz et al. (2001)
E, NU, R = 3.8e11, 0.23, 2.5e-3        # the impact case's Al2O3 (cases/case_options.hpp)


def law_options(law, stiffness):
    options = ["--tangential-law", law]
    if law == "linear_history":
        options += ["--tangential-stiffness", repr(stiffness)]
    return options


def extrapolated(at_dt, at_half):
    """Richardson extrapolation of a first-order quantity from dt and dt/2."""
    return 2 * at_half - at_dt


def extrapolated3(at_dt, at_half, at_quarter):
    """The limit of a·dt + b·dt² + ... from dt, dt/2 and dt/4, and the change from the first-order
    extrapolation of dt/2 and dt/4 (an estimate of its uncertainty)."""
    limit = (8 * at_quarter - 6 * at_half + at_dt) / 3
    return limit, abs(limit - extrapolated(at_half, at_quarter))


def main():
    settling = "--settling" in sys.argv  # figure_common's parser knows --cascade and --out only
    if settling:
        sys.argv.remove("--settling")
    a = arguments(__doc__)
    head_on = run_case(a.cascade, "impact")
    dt = head_on["dt"]
    shear = E / (2 * (1 + NU)) / (2 * (2 - NU))
    stiffness = 8 * shear * math.sqrt(R * head_on["results"]["max_overlap"])
    rows = []
    for target in ("wall", "sphere"):
        for law in LAWS:
            for angle in ANGLES:
                runs = [run_case(a.cascade, "impact", "--target", target, "--angle", angle, "--dt", step,
                                 *law_options(law, stiffness)) for step in (dt, dt / 2, dt / 4)]
                s = runs[0]
                e = s["energy"]
                # the kinetic energy before the impact: the stocks at the end less their change
                initial = (e["kinetic_translational"] + e["kinetic_rotational"] + e["elastic_normal"] +
                           e["elastic_tangential"] - s["audit"]["stock_change_J"])
                work = [r["energy"]["work_tangential_law"] for r in runs]
                limit, uncertainty = extrapolated3(*work)
                rows.append({"target": target, "law": law, "angle_deg": angle,
                             "restitution_tangential": s["results"]["restitution_tangential"],
                             "rebound_angular_velocity": s["results"]["rebound_angular_velocity"],
                             "rebound_angle_deg": s["results"]["rebound_angle_deg"],
                             "work_tangential_law_dt": work[0], "work_tangential_law_half_dt": work[1],
                             "work_tangential_law_quarter_dt": work[2], "work_tangential_law_limit": limit,
                             "work_tangential_law_limit_uncertainty": uncertainty, "kinetic_energy": initial,
                             "residual_rel": max(r["audit"]["max_residual_rel"] for r in runs)})
    with open(os.path.join(a.out, "tangential_laws.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    fig, axes = plt.subplots(2, 2, figsize=(12, 8.5))
    (a1, a2), (a3, a4) = axes
    styles = dict(zip(LAWS, ["o-", "s-", "^-", "v-"]))
    for law in LAWS:
        mine = [r for r in rows if r["law"] == law and r["target"] == "wall"]
        x = [r["angle_deg"] for r in mine]
        a1.plot(x, [r["restitution_tangential"] for r in mine], styles[law], mfc="none", ms=4, label=law)
        a2.plot(x, [r["rebound_angular_velocity"] for r in mine], styles[law], mfc="none", ms=4, label=law)
        a3.plot(x, [r["rebound_angle_deg"] for r in mine], styles[law], mfc="none", ms=4, label=law)
        for target, line in (("wall", "-"), ("sphere", ":")):
            mine = [r for r in rows if r["law"] == law and r["target"] == target]
            a4.plot([r["angle_deg"] for r in mine],
                    [r["work_tangential_law_limit"] / r["kinetic_energy"] for r in mine],
                    styles[law][0] + line, mfc="none", ms=4, color=a1.lines[-1].get_color(),
                    label=f"{law}, {target}")
    a1.plot(*zip(*KHARAZ), "k*", ms=10, label="Kharaz et al. (2001), measured")
    a1.set_ylabel("tangential restitution v_x'/v_x (centre)")
    a2.set_ylabel("rebound spin ω' [rad/s]")
    a3.set_ylabel("rebound angle of the contact point [deg]")
    a3.axhline(0, color="grey", lw=0.5)
    a4.axhline(0, color="grey", lw=0.5)
    a4.set_ylabel("work_tangential_law / kinetic energy (dt → 0)")
    a4.set_title("energy the law creates (+) or destroys (-): wall (solid), sphere (dotted)", fontsize=8)
    for ax in (a1, a2, a3, a4):
        ax.set_xlabel("incident angle [deg]")
        ax.legend(fontsize=6)
    fig.suptitle(f"Al2O3 sphere, 3.9 m/s, μ_s = 0.092, on a wall (a-c); dt = {dt:.3g} s; "
                 f"linear_history k = {stiffness:.3g} N/m", fontsize=9)
    save(fig, a.out, "tangential_laws.png")

    print("| law | target | " + " | ".join(f"{x}°" for x in ANGLES) + " |")
    print("|---|---|" + "---|" * len(ANGLES))
    for target in ("wall", "sphere"):
        for law in LAWS:
            mine = {r["angle_deg"]: r for r in rows if r["law"] == law and r["target"] == target}
            print(f"| {law} | {target} | " +
                  " | ".join(f"{mine[x]['work_tangential_law_limit'] / mine[x]['kinetic_energy']:+.1e} "
                             f"± {mine[x]['work_tangential_law_limit_uncertainty'] / mine[x]['kinetic_energy']:.0e}"
                             for x in ANGLES) +
                  " |")
    print("(work_tangential_law over the kinetic energy of the impact, extrapolated to dt -> 0 from dt, dt/2 and dt/4, "
          "± the change from the first-order extrapolation of dt/2 and dt/4; "
          f"largest closure residual {max(r['residual_rel'] for r in rows):.1e})")
    if settling:
        print("\n| law | settling teaching run: work_tangential_law [J] at dt, dt/2 -> dt -> 0 | over work_gravity |")
        print("|---|---|---|")
        # linear_history: 8 G* a between two of the bed's spheres at an overlap of 1 % of R*
        reference = run_case(a.cascade, "settling", "--t-end", "1e-4")["parameters"]
        youngs, poisson, radius = reference["youngs-modulus"], reference["poisson-ratio"], 0.5 * reference["diameter"]
        bed_stiffness = 8 * youngs / (2 * (1 + poisson)) / (2 * (2 - poisson)) * math.sqrt(0.5 * radius * 0.005 * radius)
        print(f"(linear_history: k = {bed_stiffness:.4g} N/m)")
        for law in LAWS:
            runs = [run_case(a.cascade, "settling", *law_options(law, bed_stiffness))]
            runs.append(run_case(a.cascade, "settling", *law_options(law, bed_stiffness), "--dt", repr(runs[0]["dt"] / 2)))
            work = [r["energy"]["work_tangential_law"] for r in runs]
            gravity = runs[1]["energy"]["work_gravity"]
            print(f"| {law} | {work[0]:.4e}, {work[1]:.4e} -> {extrapolated(*work):.4e} | {extrapolated(*work) / gravity:+.4f} |")


if __name__ == "__main__":
    main()
