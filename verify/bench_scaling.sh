#!/bin/bash
# Cost per particle-step against the number of spheres, 1 000 to 200 000 in a dense bed: the
# cost is linear in N when the rate is the same at every size. A settled bed of the peers' scene
# (verify/peers, 2 000 spheres of 2 mm in a 40 mm square box, the peers' material, dt = 1e-5 s)
# is made once and tiled side by side (verify/tile_scene.py) into beds of 1 000 (its first half
# by id, which is the lower half) to 200 000 spheres of the same local structure. Each bed then
# runs NSTEPS steps of the full audited model, pinned to CPU 0; the rate is the run loop's
# (summary.json particle_steps_per_s, start-up and the end-of-run results excluded), the memory
# the whole process's peak resident set (GNU time). It prints one row per size and the ratio of
# the fastest to the slowest rate, and writes the rows to WORK/scaling.csv (verify/plot_speed.py).
#
# usage: bash verify/bench_scaling.sh CASCADE [NSTEPS] [SIZES...]
#   CASCADE  path to a Release build's cascade binary
#   NSTEPS   steps per size (default 2000: 0.02 s, the bed at rest)
#   SIZES    default 1000 2000 8000 18000 50000 200000 (tilings 1x1 .. 10x10 of the 2 000 bed)
#   env      PEERS (default verify/peers), WORK (default /tmp/cascade-scaling)
# Time: about 20 min on the reference machine, most of it the 200 000 bed.
set -u
CASCADE=$(realpath "${1:?path to cascade}"); NSTEPS=${2:-2000}; shift; [ $# -gt 0 ] && shift
SIZES=${*:-"1000 2000 8000 18000 50000 200000"}
HERE=$(cd "$(dirname "$0")" && pwd)
PEERS=${PEERS:-$HERE/peers}
WORK=${WORK:-/tmp/cascade-scaling}
PY=/usr/bin/python3
[ -d "$PEERS" ] || { echo "bench_scaling: no peers folder at $PEERS (set PEERS=...)" >&2; exit 2; }
command -v taskset >/dev/null && [ -x /usr/bin/time ] || { echo "bench_scaling: needs taskset and /usr/bin/time (apt-get install util-linux time)" >&2; exit 2; }
mkdir -p "$WORK"; cd "$WORK" || exit 2
material="--dt 1e-5 --stop-kinetic-fraction 0 --youngs-modulus 1e7 --poisson-ratio 0.3 --sliding-friction 0.3 \
--normal-damping 0.03533 --tangential-damping 0.03533 --rolling-friction 5e-6 --density 2500"

# the settled 2 000 bed: the peers' scene after 0.3 s (settled by 0.2 s)
if [ ! -f settled_2000.data ]; then
    $PY "$PEERS/scene.py" 2000 >/dev/null || exit 2
    echo "bench_scaling: settling the 2 000-sphere base bed (0.3 s, about 2 min)"
    # shellcheck disable=SC2086
    taskset -c 0 "$CASCADE" run settling --initial-state scene_2000.data $material --t-end 0.3 --quiet \
        --overwrite --out base >/dev/null || { echo "bench_scaling: the base bed failed (see $WORK/base)" >&2; exit 1; }
    cp base/state.data settled_2000.data
fi

rates=()
# the same rows as CSV, for verify/plot_speed.py
echo "particles,tiling,steps,loop_s,particle_steps_per_s,peak_mib,date" >"$WORK/scaling.csv"
printf "%-8s %-8s %10s %16s %12s %10s\n" N tiling "loop s" "particle-steps/s" "ns/p-step" "peak MiB"
for n in $SIZES; do
    case $n in
        1000) tiles="1 1"; keep=1000 ;;
        *) k=$($PY -c "import math; k=round(math.sqrt($n/2000)); print(k if k*k*2000==$n else 0)")
           [ "$k" -gt 0 ] || { echo "bench_scaling: $n is not 1000 or 2000 k^2"; continue; }
           tiles="$k $k"; keep=$n ;;
    esac
    # shellcheck disable=SC2086
    $PY "$HERE/tile_scene.py" settled_2000.data $tiles "bed_$n.data" "$keep" || exit 2
    t_end=$($PY -c "print(repr($NSTEPS * 1e-5))")
    # shellcheck disable=SC2086
    taskset -c 0 /usr/bin/time -v "$CASCADE" run settling --initial-state "bed_$n.data" $material --t-end "$t_end" \
        --output-interval "$t_end" --quiet --overwrite --out "run_$n" >"run_$n.log" 2>"run_$n.time" \
        || { echo "bench_scaling: N=$n failed (see $WORK/run_$n.log)"; continue; }
    peak=$(awk -F': ' '/Maximum resident set size/{printf "%.0f", $2/1024}' "run_$n.time")
    read -r rate loop <<<"$($PY -c "
import json; d = json.load(open('run_$n/summary.json'))
r = d['particle_steps_per_s']; print(r, d['particles'] * d['steps'] / r)")"
    rates+=("$rate")
    echo "$n,${tiles/ /x},$NSTEPS,$loop,$rate,$peak,$(date -u +%F)" >>"$WORK/scaling.csv"
    printf "%-8s %-8s %10.2f %16.3g %12.1f %10s\n" "$n" "${tiles/ /x}" "$loop" "$rate" "$($PY -c "print(1e9/$rate)")" "$peak"
done
$PY -c "
r = [float(x) for x in '${rates[*]}'.split()]
print('fastest / slowest rate: %.2f (linear cost: 1; the target is within 1.3)' % (max(r) / min(r)) if r else 'no runs')"
echo "(written to $WORK/scaling.csv)"
