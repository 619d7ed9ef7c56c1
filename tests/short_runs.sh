#!/bin/bash
# A short run of every case, each must complete (status 0) with a closed ledger. Run in the
# normal build and, from .ci/run, in the AddressSanitizer/UndefinedBehaviorSanitizer build,
# where any memory error or undefined behaviour aborts the run.
set -u
CASCADE=${1:?path to cascade}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
while IFS='|' read -r name args; do
    # shellcheck disable=SC2086
    if "$CASCADE" run $args --quiet --out "$work/$name" >"$work/$name.log" 2>&1 &&
        grep -q '"closed": true' "$work/$name/summary.json"; then
        echo "ok: $name"
    else
        echo "FAIL: $name: $(tail -3 "$work/$name.log")"; fails=$((fails+1))
    fi
done <<'RUNS'
impact|impact --angle 30 --normal-damping 0.3 --tangential-damping 0.3 --record-history
impact_sphere|impact --target sphere --spin 500
rolling|rolling --t-end 0.01 --slope 1
settling|settling --particles 100 --t-end 0.01 --checkpoint-interval 0.005
cooling|cooling --particles 200 --t-end 0.001
stack|stack --particles 4
fluidization|fluidization --particles 150 --bed-width 0.02 --column-height 0.05 --cells-x 4 --cells-z 10 --settle-time 0.01 --ramp-time 0.01 --hold-time 0.005 --t-end 0.02
RUNS
echo "$fails failed"
[ $fails -eq 0 ]
