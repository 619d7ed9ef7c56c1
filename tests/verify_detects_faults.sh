#!/bin/bash
# Each fault-injection build must fail the verification checks that guard the broken term,
# and pass a check that does not depend on it (so the failure is specific, not a crash).
set -u
dir=${1:?folder of the cascade_fault_N builds}
fails=0; passes=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
expect() {  # expect <fault> <regex that must fail> <regex that must pass>
    local exe="$dir/cascade_fault_$1"
    if "$exe" verify --only "$2" >"$work/fault_$1.txt" 2>&1; then
        echo "FAIL: fault $1 was not detected by checks '$2'"; fails=$((fails+1))
    else
        echo "ok: fault $1 detected: $(grep -c FAIL "$work/fault_$1.txt") of checks '$2' fail"; passes=$((passes+1))
    fi
    if "$exe" verify --only "$3" >/dev/null 2>&1; then
        echo "ok: fault $1 leaves checks '$3' passing"; passes=$((passes+1))
    else
        echo "FAIL: fault $1 also breaks unrelated checks '$3'"; fails=$((fails+1))
    fi
}
expect 1 '^rolling\.friction' '^elastic'
expect 2 '^damped.*closed form/|restitution vs closed' '^elastic'
expect 3 '^elastic.*(contact_duration|max_overlap|max_normal_force)' '^spin\.rolling_contact'
echo "$passes passed, $fails failed"
[ $fails -eq 0 ]
