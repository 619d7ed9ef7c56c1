#!/bin/bash
# Stress test of the extremes (CTest label `stress`): friction up to mu_s = 1, dense
# packs under 100 times gravity, and beds resting for 10^6 steps. Each run must complete with the
# ledger closed; what else each must show, and why that tolerance, is said where it is checked.
# Impact speeds up to 100 m/s, E from 1e5 to 1e11 Pa and a size ratio of 10:1 are in
# tests/stress_dt_sweep.sh.
#
# usage: bash tests/stress_extremes.sh CASCADE
#   env REST_PARTICLES (default 300): spheres in the resting bed; REST_STEPS (default 1000000)
set -u
CASCADE=${1:?path to cascade}
PY=/usr/bin/python3
REST_PARTICLES=${REST_PARTICLES:-300}
REST_STEPS=${REST_STEPS:-1000000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
verdict() {  # print the python check's lines; count a FAIL
    local out=$1
    echo "$out"
    if grep -q '^  FAIL' <<<"$out"; then fails=$((fails + 1)); fi
}
# run NAME ARGS...: run a case into $work/NAME; exit status 0 required
run() {
    local name=$1; shift
    if ! "$CASCADE" run "$@" --quiet --overwrite --out "$work/$name" >"$work/$name.log" 2>&1; then
        echo "  FAIL $name: exit status $? ($(tail -1 "$work/$name.log"))"
        fails=$((fails + 1))
        return 1
    fi
}

echo "1. sliding friction mu_s = 1: damped oblique impacts on a wall and on a sphere, 5 to 85 deg"
for target in wall sphere; do
    for angle in 5 20 45 70 85; do
        run "mu1_${target}_$angle" impact --target "$target" --angle "$angle" --sliding-friction 1 \
            --normal-damping 0.3 --tangential-damping 0.3 || continue
        # With c_n = c_t = 0.3 the contact loses energy: the kinetic energy after the rebound
        # stays below the approach's (Table 1's tangential law can create a little energy,
        # core/README.md, energy consistency, but far less than the damping takes: e = 0.39 here). On the wall the
        # normal restitution is the closed form's to 5e-3: friction does not enter the normal
        # law, and the damped e's own error at the default dt (t_c/50) is 1e-3 to 2e-3
        # (verify/bench_accuracy.py: it oscillates with the phase of the contact's start). Between
        # two spheres the contact normal turns during an oblique contact, so e_n along the first
        # normal is not the law's restitution (at 85 deg it is even negative) and is not checked.
        verdict "$($PY - "$work/mu1_${target}_$angle/summary.json" "$target" "$angle" <<'EOF'
import json, math, sys
s = json.load(open(sys.argv[1])); target, angle = sys.argv[2], sys.argv[3]
p = s["parameters"]; r = s["results"]; e = s["energy"]
radius = p["diameter"] / 2; m = p["density"] * 4 / 3 * math.pi * radius**3
before = 0.5 * m * p["speed"] ** 2
after = e["kinetic_translational"] + e["kinetic_rotational"]
b = 0.3 * math.sqrt(0.9); closed = math.exp(-math.pi * b / math.sqrt(1 - b * b))
ok = s["audit"]["closed"] and after < before and (target == "sphere" or abs(r["restitution_normal"] - closed) < 5e-3)
print("  %s %s %s deg: kinetic energy after/before %.4f, e_n %.5f (closed form %.5f), e_t %s, residual_rel %.1e"
      % ("ok  " if ok else "FAIL", target, angle, after / before, r["restitution_normal"], closed,
         "%.4f" % r["restitution_tangential"] if r["restitution_tangential"] is not None else "-",
         s["audit"]["max_residual_rel"]))
EOF
)"
    done
done

echo "2. sliding friction mu_s = 1 in a poured bed (300 spheres, 0.5 s)"
# At the default dt (3.9e-6 s) and at 2e-6 s the bed must complete, come to rest and never see a
# dissipation channel decrease in a step. This bed is where booking the dashpots' work at the
# actual velocity as their dissipation would fall by 3.6e-10 of the ledger scale in one step (a
# sticking contact's velocity reversing within it) and trip the alarm at the default dt; the ledger
# books their dissipation at the velocity they were evaluated at (core/README.md, energy ledger). A
# sign error stops a run at once (the fault-injection build).
for dt in default 2e-6; do
    dt_option=(); [ $dt != default ] && dt_option=(--dt $dt)
    run "mu1_bed_$dt" settling --particles 300 --sliding-friction 1 --t-end 0.5 "${dt_option[@]}" --stop-kinetic-fraction 0 &&
        verdict "$($PY - "$work/mu1_bed_$dt/summary.json" "$dt" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1])); a = s["audit"]; e = s["energy"]
# At rest: the kinetic energy below 1e-6 of what the fall released (settling's own stop rule).
# Integration error: the booked normal stock within 1e-4 of the Hertz potential (observed 3e-6
# at mu_s = 0.3 and the default dt, verify/bench_accuracy.py); the ledger closes; no dissipation
# channel decreased in any step (worst_dissipation_decrease_rel 0: a dashpot's own dissipation
# is non-negative contact by contact, slip and release are by construction).
released = e["work_gravity"]
kinetic = e["kinetic_translational"] + e["kinetic_rotational"]
ok = (a["closed"] and a["max_physical_residual_rel"] < 1e-4 and kinetic < 1e-6 * released
      and a["worst_dissipation_decrease_rel"] <= 1e-15)
print("  %s dt %s: kinetic/released %.1e, max integration error %.1e, worst decrease of a dissipation channel %.1e, "
      "damping_prediction %.2e J of %.3e J dissipated by the dashpots, residual_rel %.1e"
      % ("ok  " if ok else "FAIL", sys.argv[2], kinetic / released, a["max_physical_residual_rel"],
         a["worst_dissipation_decrease_rel"], e["damping_prediction"],
         e["dissipation_normal_damping"] + e["dissipation_tangential_damping"], a["max_residual_rel"]))
EOF
)"
done

echo "3. dense packs under 100 g"
run stack_100g stack --gravity 981 --particles 25 &&
    verdict "$($PY - "$work/stack_100g/summary.json" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1])); r = s["results"]; a = s["audit"]
# Static overlaps of a 25-sphere column at 100 g against Hertz's closed form (Johnson 1985, 4.2),
# to 1e-9 as verify stack.* at 1 g (observed 1e-10): the bottom overlap is ~10 % of R here.
ok = a["closed"] and r["max_overlap_error_rel"] < 1e-9
print("  %s stack of 25 at 100 g: bottom overlap %.3g of R, max overlap error %.1e (tolerance 1e-9), residual_rel %.1e"
      % ("ok  " if ok else "FAIL", r["overlaps"][0] / (s["parameters"]["diameter"] / 2), r["max_overlap_error_rel"],
         a["max_residual_rel"]))
EOF
)"
# A bed poured at 1 g, then loaded at 100 g: its contacts' overlaps grow 100^(2/3) = 22 times.
run bed_1g settling --particles 300 --t-end 0.4 --stop-kinetic-fraction 0 &&
run bed_100g settling --initial-state "$work/bed_1g/state.data" --gravity 981 --t-end 0.05 --stop-kinetic-fraction 0 &&
    verdict "$($PY - "$work/bed_100g/summary.json" "$work/bed_1g/summary.json" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1])); a = s["audit"]; e = s["energy"]
s1 = json.load(open(sys.argv[2]))
# The default dt rule sizes the step by the contact time at the impact speed the load gives
# (summary time_step): the integration error stays at the 1 g level (< 1e-4) and the bed comes
# to rest again; the elastic stock grows about 100^(5/3) = 2150 times (Hertz: U ~ F^(5/3)).
released = e["work_gravity"]
kinetic = e["kinetic_translational"] + e["kinetic_rotational"]
growth = e["elastic_normal"] / s1["energy"]["elastic_normal"]
ok = a["closed"] and a["max_physical_residual_rel"] < 1e-4 and kinetic < 1e-6 * released and 1000 < growth < 5000
print("  %s bed of 300 loaded at 100 g: dt %.3g s, kinetic/released %.1e, elastic stock x %.0f, max integration error"
      " %.1e, residual_rel %.1e" % ("ok  " if ok else "FAIL", s["dt"], kinetic / released, growth,
                                    a["max_physical_residual_rel"], a["max_residual_rel"]))
EOF
)"

echo "4. resting for $REST_STEPS steps"
# A column at rest: it must stay exactly where Hertz puts it.
run rest_stack stack --particles 10 --rest-fraction 0 --dt 1e-5 --t-end "$($PY -c "print(1e-5 * ($REST_STEPS + 100000))")" &&
    verdict "$($PY - "$work/rest_stack/summary.json" "$work/rest_stack/state.data" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1])); r = s["results"]; a = s["audit"]
xy = 0.0
lines = open(sys.argv[2]).read().split("\n")
start = [k for k, l in enumerate(lines) if l.startswith("Atoms")][0] + 2
for l in lines[start:]:
    if not l.strip():
        break
    f = l.split()
    xy = max(xy, abs(float(f[4])), abs(float(f[5])))
# After 1.1e6 steps the overlaps are Hertz's to 1e-9 (as verify stack.*), no sphere has moved
# sideways at all (the column is symmetric: any x or y is numerical drift), and no energy appeared.
ok = a["closed"] and r["max_overlap_error_rel"] < 1e-9 and xy == 0.0 and r["final_kinetic_energy"] < 1e-25
print("  %s column of 10, %d steps: overlap error %.1e, largest |x|, |y| %.1e m, kinetic %.1e J, residual_rel %.1e"
      % ("ok  " if ok else "FAIL", s["steps"], r["max_overlap_error_rel"], xy, r["final_kinetic_energy"], a["max_residual_rel"]))
EOF
)"
# A poured bed with friction and rolling resistance: settle for 10^5 steps, then rest for
# REST_STEPS more; the planned stop and the resume keep every contact's history.
settle=100000
t_end=$($PY -c "print(4e-6 * ($settle + $REST_STEPS))")
if run rest_bed settling --particles "$REST_PARTICLES" --t-end "$t_end" --stop-kinetic-fraction 0 \
       --dt 4e-6 --output-interval 0.01 --stop-after-steps "$settle"; then
    cp "$work/rest_bed/state.data" "$work/rest_bed_settled.data"
    if "$CASCADE" run --resume "$work/rest_bed" >"$work/rest_bed_resume.log" 2>&1; then
        verdict "$($PY - "$work/rest_bed" "$work/rest_bed_settled.data" "$settle" <<'EOF'
import csv, json, math, sys
out, settled, settle = sys.argv[1], sys.argv[2], int(sys.argv[3])
s = json.load(open(out + "/summary.json")); a = s["audit"]
def positions(path):
    lines = open(path).read().split("\n")
    start = [k for k, l in enumerate(lines) if l.startswith("Atoms")][0] + 2
    at = {}
    for l in lines[start:]:
        if not l.strip():
            break
        f = l.split()
        at[int(f[0])] = [float(x) for x in f[4:7]]
    return at
p0, p1 = positions(settled), positions(out + "/state.data")
radius = s["parameters"]["diameter"] / 2
moved = max(math.dist(p0[k], p1[k]) for k in p0) / radius
rows = [r for r in csv.DictReader(open(out + "/energy.csv")) if int(r["step"]) >= settle]
stock = lambda r: sum(float(r[k]) for k in ("kinetic_translational", "kinetic_rotational", "elastic_normal",
                                            "elastic_tangential", "potential_gravity"))
m = [stock(r) for r in rows]
rise = max(m[j + 1] - m[j] for j in range(len(m) - 1))
scale = abs(m[0])
# Energy creep: the mechanical energy (booked stocks) never rises from one row to the next by
# more than round-off of its sum (1e-12 of it; observed: it never rises). Drift: the bed may
# still relax (damped creep under its weight), but that must die out. The rest is cut into ten
# equal spans; the potential energy lost in the last is at most half the most lost in any
# (a numerical drift has a constant rate, so about 1; a bed whose creep rate falls off as
# t^(-1/2) from the pour, 0.4 s before the rest, to its end 4 s later gives (0.6/4.2)^(1/2) =
# 0.38; observed 0.23 at this seed, 0.02 and 0.12 at seeds 1 and 3, and 0.8-1.0 for variants
# of the law that creep). No sphere moves 1 % of its radius (observed 1.1e-3 R with 300
# spheres); a late collapse of an arch (seed 2: 0.2 R) fails here, though it is physical.
u = [float(r["potential_gravity"]) for r in rows]
span = (len(u) - 1) // 10
lost = [u[k * span] - u[(k + 1) * span] for k in range(10)]
first, second = u[0] - u[len(u) // 2], u[len(u) // 2] - u[-1]
decays = lost[-1] <= 0.5 * max(lost) or sum(abs(x) for x in lost) < 1e-15 * scale
kinetic = float(rows[-1]["kinetic_translational"]) + float(rows[-1]["kinetic_rotational"])
ok = a["closed"] and rise <= 1e-12 * scale and decays and moved < 1e-2
print("  %s bed of %d, %d steps at rest: largest rise of the mechanical energy %.1e of it, potential lost %.2e J"
      " then %.2e J (last tenth over the largest %.2f), largest displacement %.1e R, kinetic at the end %.1e J,"
      " residual_rel %.1e"
      % ("ok  " if ok else "FAIL", s["particles"], s["steps"] - settle, rise / scale, first, second,
         lost[-1] / max(lost) if max(lost) > 0 else 0.0, moved, kinetic, a["max_residual_rel"]))
EOF
)"
    else
        echo "  FAIL rest_bed: the resume failed ($(tail -1 "$work/rest_bed_resume.log"))"
        fails=$((fails + 1))
    fi
fi

if [ $fails -gt 0 ]; then echo "stress_extremes: $fails FAILED"; exit 1; fi
echo "stress_extremes: every extreme run completed, closed its ledger and showed what it must"
