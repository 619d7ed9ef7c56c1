#!/bin/bash
# Cascade against the peer codes on the peers' settling scene (verify/peers): the same
# initial positions and velocities (read from the scene file), box, material, dt and step count.
# Every code runs serially, pinned to CPU 0, timed as a whole process by GNU time. The codes take
# turns within each repetition (cascade, then each peer, then cascade again ...), so that a noisy
# neighbour slows all of them alike. The script prints each run, the median wall time and
# particle-steps/s of each code, and the ratio of Cascade's rate to each peer's, and writes the
# table to WORK/peers_N_NSTEPS.csv (verify/plot_speed.py draws it).
#
# usage: bash verify/bench_peers.sh CASCADE N NSTEPS [codes...]
#   CASCADE  path to a Release build's cascade binary
#   codes    any of: liggghts_cdt liggghts lammps yade cascade_no_ledger (default: liggghts_cdt liggghts lammps)
#            cascade_no_ledger needs NO_LEDGER=path to a build configured with -DCASCADE_LEDGER_NOOP=ON
#   env      RUNS (default 3), PEERS (default verify/peers), WORK (default /tmp/cascade-bench)
#   e.g.     bash verify/bench_peers.sh build/cascade 2000 50000
#
# Mapping of the scene's material to Cascade's Table 1 law (the peers' decks say how they map it):
#   E = 1e7 Pa, nu = 0.3, mu_s = 0.3, rho = 2500 kg/m^3, d = 2 mm: the same.
#   restitution 0.9: --normal-damping 0.03533. That is the c_n whose damping ratio
#     b = c_n sqrt(0.9) gives exp(-pi b / sqrt(1 - b^2)) = 0.9.
#   rolling friction 0.01 R* (5e-6 m for two 2 mm spheres): --rolling-friction 5e-6 [m].
#   tangential damping: --tangential-damping 0.03533, the normal damping ratio.
#     LIGGGHTS' and LAMMPS' tangential dashpots are not Table 1's.
#   Differences that cannot be removed:
#   - Table 1's tangential law is Mindlin-Deresiewicz with its nonlinear spring and its Coulomb
#     limit; the peers use a linear Mindlin spring and a Coulomb slider.
#   - Table 1's rolling friction is a constant torque mu_r |f_n|. LIGGGHTS' cdt is the closest to
#     it; epsd2 and LAMMPS' sds are spring-sliders.
#   - Cascade books the energy ledger at every step; the peers book none.
set -u
CASCADE=${1:?path to cascade}; N=${2:?N}; S=${3:?nsteps}; shift 3
CODES=${*:-"liggghts_cdt liggghts lammps"}
RUNS=${RUNS:-3}
HERE=$(cd "$(dirname "$0")" && pwd)
PEERS=${PEERS:-$HERE/peers}
WORK=${WORK:-/tmp/cascade-bench}
CASCADE=$(realpath "$CASCADE")
[ -n "${NO_LEDGER:-}" ] && NO_LEDGER=$(realpath "$NO_LEDGER")
[ -d "$PEERS" ] || { echo "bench_peers: no peers folder at $PEERS (set PEERS=...)" >&2; exit 2; }
command -v taskset >/dev/null && [ -x /usr/bin/time ] || { echo "bench_peers: needs taskset and /usr/bin/time (apt-get install util-linux time)" >&2; exit 2; }
mkdir -p "$WORK"; cd "$WORK" || exit 2
[ -f "scene_$N.data" ] || /usr/bin/python3 "$PEERS/scene.py" "$N" >/dev/null || exit 2
cp "$PEERS"/settle.lammps "$PEERS"/settle.liggghts "$PEERS"/settle_yade.py .
export OMP_NUM_THREADS=1
EV=$(( S / 10 )); [ $EV -lt 1 ] && EV=1
T_END=$(python3 -c "print(repr($S * 1e-5))")
material="--dt 1e-5 --t-end $T_END --stop-kinetic-fraction 0 --youngs-modulus 1e7 --poisson-ratio 0.3 \
--sliding-friction 0.3 --normal-damping 0.03533 --tangential-damping 0.03533 --rolling-friction 5e-6 --density 2500"

command_of() {
    case $1 in
        cascade) echo "$CASCADE run settling --initial-state scene_$N.data $material --quiet --overwrite --out run_cascade" ;;
        cascade_no_ledger)
            [ -n "${NO_LEDGER:-}" ] || return 1
            echo "$NO_LEDGER run settling --initial-state scene_$N.data $material --quiet --overwrite --out run_no_ledger" ;;
        lammps) command -v lmp >/dev/null || return 1
            echo "lmp -in settle.lammps -var N $N -var nsteps $S -var ethermo $EV -log none" ;;
        liggghts) command -v liggghts >/dev/null || return 1
            echo "liggghts -in settle.liggghts -var N $N -var nsteps $S -var ethermo $EV -log none" ;;
        liggghts_cdt) command -v liggghts >/dev/null || return 1
            echo "liggghts -in settle.liggghts -var N $N -var nsteps $S -var ethermo $EV -var rolling cdt -log none" ;;
        yade) command -v yade >/dev/null || return 1
            echo "yade -j1 -n -x settle_yade.py $N $S $EV" ;;
        *) return 1 ;;
    esac
}

all="cascade"
for c in $CODES; do
    if command_of "$c" >/dev/null; then all="$all $c"; else echo "bench_peers: skipping $c (not installed or not configured)"; fi
done
declare -A walls
for r in $(seq 1 "$RUNS"); do
    for c in $all; do
        log="$WORK/bench_${c}_${N}_${S}_run$r.log"
        # shellcheck disable=SC2046
        taskset -c 0 /usr/bin/time -v $(command_of "$c") >"$log" 2>"$log.time"
        status=$?
        w=$(awk -F': ' '/Elapsed \(wall clock\)/{n=split($2,a,":"); s=0; for(i=1;i<=n;i++) s=s*60+a[i]; print s}' "$log.time")
        peak=$(awk -F': ' '/Maximum resident set size/{printf "%.1f", $2/1024}' "$log.time")
        [ $status -eq 0 ] || echo "bench_peers: $c run $r exited with status $status (see $log)"
        walls[$c]="${walls[$c]:-} $w"
        echo "run $r  $c  N=$N steps=$S  wall ${w} s  peak ${peak} MiB"
    done
done
median() { printf "%s\n" $1 | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}'; }
echo
printf "%-18s %8s %12s %16s\n" code N "median s" "particle-steps/s"
cascade_median=$(median "${walls[cascade]}")
# the same table as CSV, for verify/plot_speed.py
csv="$WORK/peers_${N}_${S}.csv"
echo "code,particles,steps,runs,median_wall_s,particle_steps_per_s,date" >"$csv"
for c in $all; do
    m=$(median "${walls[$c]}")
    printf "%-18s %8d %12s %16s\n" "$c" "$N" "$m" "$(python3 -c "print('%.3g' % ($N * $S / $m))")"
    echo "$c,$N,$S,$RUNS,$m,$(python3 -c "print('%.6g' % ($N * $S / $m))"),$(date -u +%F)" >>"$csv"
done
echo "(written to $csv)"
echo
for c in $all; do
    [ "$c" = cascade ] && continue
    m=$(median "${walls[$c]}")
    if [ "$c" = cascade_no_ledger ]; then
        echo "ledger overhead: cascade takes $(python3 -c "print('%.1f' % (100 * ($cascade_median / $m - 1)))") % longer than cascade_no_ledger"
        # the forces come from the same code in both builds: the trajectories must be identical
        if cmp -s run_cascade/state.data run_no_ledger/state.data; then
            echo "cascade and cascade_no_ledger end in bit-identical states (state.data)"
        else
            echo "MISMATCH: cascade and cascade_no_ledger end in different states: the bookkeeping changed the forces"
        fi
    else
        echo "ratio cascade / $c (particle-steps/s): $(python3 -c "print('%.2f' % ($m / $cascade_median))")"
    fi
done
