#!/bin/bash
# Every figure script runs and writes its PNG: the run-folder scripts on a short settling run
# with snapshots, the verification ones with their own runs. Needs Debian's python3-matplotlib
# and python3-numpy (.ci/setup installs them).
set -u
CASCADE=${1:?path to cascade}
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
"$CASCADE" run settling --particles 300 --t-end 0.08 --output-interval 0.002 --snapshot-interval 0.01 --profile-interval 0.005 \
    --quiet --out "$work/run" >/dev/null 2>&1 || { echo "FAIL: the settling run"; exit 1; }
for script in energy_evolution dissipation_shares contacts_vs_dissipation bed_snapshot dissipation_map bed_profiles; do
    if /usr/bin/python3 "$here/paper-figures/$script.py" "$work/run" "$work/$script.png" >"$work/log" 2>&1 &&
        [ -s "$work/$script.png" ]; then echo "ok: $script"; else echo "FAIL: $script: $(tail -3 "$work/log")"; fails=$((fails+1)); fi
done
"$CASCADE" run fluidization --particles 150 --bed-width 0.02 --column-height 0.05 --cells-x 4 --cells-z 10 \
    --settle-time 0.01 --ramp-time 0.01 --hold-time 0.005 --t-end 0.03 --output-interval 0.001 --snapshot-interval 0.01 \
    --quiet --out "$work/fluid" >/dev/null 2>&1 || { echo "FAIL: the fluidization run"; exit 1; }
if /usr/bin/python3 "$here/paper-figures/fluidization.py" "$work/fluid" "$work/fluidization.png" >"$work/log" 2>&1 &&
    [ -s "$work/fluidization.png" ]; then echo "ok: fluidization"; else echo "FAIL: fluidization: $(tail -3 "$work/log")"; fails=$((fails+1)); fi
"$CASCADE" run fluidization --particles 150 --bed-width 0.02 --column-height 0.05 --cells-x 4 --cells-z 10 \
    --settle-time 0.01 --superficial-velocity 3 --t-end 0.06 --statistics-start 0.02 --average-interval 0.002 \
    --quiet --out "$work/averaged" >/dev/null 2>&1 || { echo "FAIL: the averaged fluidization run"; exit 1; }
if /usr/bin/python3 "$here/paper-figures/bed_averages.py" "$work/averaged" "$work/bed_averages.png" >"$work/log" 2>&1 &&
    [ -s "$work/bed_averages.png" ]; then echo "ok: bed_averages"; else echo "FAIL: bed_averages: $(tail -3 "$work/log")"; fails=$((fails+1)); fi
if /usr/bin/python3 "$here/paper-figures/clusters_energy.py" "$work/averaged" "$work/clusters_energy.png" >"$work/log" 2>&1 &&
    [ -s "$work/clusters_energy.png" ]; then echo "ok: clusters_energy"; else echo "FAIL: clusters_energy: $(tail -3 "$work/log")"; fails=$((fails+1)); fi
for script in impact_force restitution oblique_impacts tangential_laws convergence cooling_haff; do
    if /usr/bin/python3 "$here/paper-figures/$script.py" --cascade "$CASCADE" --out "$work/figures" >"$work/log" 2>&1 &&
        [ -s "$work/figures/$script.png" ]; then echo "ok: $script"; else echo "FAIL: $script: $(tail -3 "$work/log")"; fails=$((fails+1)); fi
done
# the speed figure from the benchmarks' committed tables (verify/figures/speed_*.csv)
if /usr/bin/python3 "$here/verify/plot_speed.py" --peers "$here"/verify/figures/speed_peers_*.csv \
    --scaling "$here/verify/figures/speed_scaling.csv" --sparse "$here/verify/figures/speed_sparse.csv" \
    --out "$work/speed.png" >"$work/log" 2>&1 && [ -s "$work/speed.png" ]; then echo "ok: speed"
else echo "FAIL: speed: $(tail -3 "$work/log")"; fails=$((fails+1)); fi
echo "$fails failed"
[ $fails -eq 0 ]
