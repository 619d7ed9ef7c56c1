#!/bin/bash
# The report page (cases/report.hpp) of a short settling run, of a failed run (a time step far above
# the stability limit: a sphere moves more than half its radius in one step), of a short fluidization run and of a stopped run: each page is one
# self-contained file (no script, nothing fetched) with the closure sentence and the ledger's
# channels; the failed run's page names the guard that stopped it; `cascade report` refuses a
# folder that is not a run's. In a real browser (headless Chromium) the rendered page's text is
# checked too and a screenshot kept in ARTEFACTS (default: the build's tests/report-artefacts);
# without a browser that part is skipped with a message.
set -u
CASCADE=${1:?path to cascade}
ARTEFACTS=${2:-$(dirname "$CASCADE")/tests/report-artefacts}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$ARTEFACTS"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
browser=$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)

check_page() {  # name, expected status word, extra text the page must show
    local name=$1 status=$2 extra=$3 page="$work/$1/report.html"
    [ -s "$page" ] || { fail "$name: no report.html"; return; }
    grep -q "The books closed: the largest relative residual over the run was" "$page" || fail "$name: no closure sentence"
    for channel in work_gravity dissipation_normal_damping dissipation_sliding_friction kinetic_translational; do
        grep -q "$channel" "$page" || fail "$name: channel $channel missing"
    done
    grep -q "Status: $status" "$page" || fail "$name: status $status not shown"
    [ -z "$extra" ] || grep -q "$extra" "$page" || fail "$name: '$extra' not shown"
    grep -qi "<script" "$page" && fail "$name: the page has a script"
    grep -o 'src="[^"]*"\|href="http[^"]*"' "$page" | grep -q . && fail "$name: the page refers to another resource"
    if [ -n "$browser" ]; then
        local dom="$work/$name.dom.html"
        timeout 120 "$browser" --headless --no-sandbox --disable-gpu --dump-dom "file://$page" >"$dom" 2>/dev/null ||
            { fail "$name: the browser did not render the page"; return; }
        grep -q "The books closed" "$dom" || fail "$name: the rendered page lacks the closure sentence"
        grep -q "dissipation_normal_damping" "$dom" || fail "$name: the rendered page lacks the channels"
        timeout 120 "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1100,4200 \
            --screenshot="$ARTEFACTS/$name.png" "file://$page" >/dev/null 2>&1 || fail "$name: no screenshot"
        [ -s "$ARTEFACTS/$name.png" ] || fail "$name: the screenshot is empty"
    fi
    echo "checked: $name"
}

"$CASCADE" run settling --particles 200 --t-end 0.05 --quiet --report --out "$work/settling" >"$work/settling.log" 2>&1 ||
    fail "settling: the run failed: $(tail -2 "$work/settling.log")"
check_page settling completed ""
"$CASCADE" run settling --particles 200 --t-end 0.05 --dt 2e-4 --allow-unstable-dt --quiet --report \
    --out "$work/failed" >"$work/failed.log" 2>&1 && fail "failed: the run did not fail"
check_page failed failed "The run stopped: step too long"
"$CASCADE" run fluidization --particles 150 --bed-width 0.02 --column-height 0.05 --cells-x 4 --cells-z 10 \
    --settle-time 0.01 --ramp-time 0.01 --hold-time 0.005 --t-end 0.02 --quiet --out "$work/fluidization" \
    >"$work/fluidization.log" 2>&1 || fail "fluidization: the run failed: $(tail -2 "$work/fluidization.log")"
"$CASCADE" report "$work/fluidization" >/dev/null || fail "fluidization: cascade report failed"
check_page fluidization completed "The gas ledger closed"
grep -q "Against references" "$work/fluidization/report.html" && grep -q "Ergun (1952)" "$work/fluidization/report.html" ||
    fail "fluidization: the results' references (U_mf against Ergun) are missing"
grep -q "the gas&#39;s ledger against time" "$work/fluidization/report.html" ||
    fail "fluidization: the gas ledger's series are missing"

# a planned interruption (a checkpoint and a stop, as after a signal) also writes its page
"$CASCADE" run settling --particles 200 --t-end 0.05 --stop-after-steps 50 --quiet --report \
    --out "$work/stopped" >/dev/null 2>&1
grep -q "Status: stopped after 50 steps" "$work/stopped/report.html" 2>/dev/null &&
    grep -q "The books closed" "$work/stopped/report.html" || fail "stopped: no page, or its status is not shown"
echo "checked: stopped"

# the regression view: a run against itself repeated (same input, same binary: no channel differs)
# and against a run with another normal damping (the channels and that parameter differ)
"$CASCADE" run settling --particles 200 --t-end 0.05 --quiet --out "$work/again" >/dev/null 2>&1
"$CASCADE" run settling --particles 200 --t-end 0.05 --normal-damping 0.5 --quiet --out "$work/damped" >/dev/null 2>&1
"$CASCADE" report "$work/settling" --vs "$work/again" >/dev/null &&
    grep -q '<p id="channels-summary">0 of ' "$work/settling/report_vs.html" ||
    fail "--vs: a repeated run differs: $(grep -o '<p id="channels-summary">[^<]*' "$work/settling/report_vs.html")"
"$CASCADE" report "$work/settling" --vs "$work/damped" >/dev/null &&
    ! grep -q '<p id="channels-summary">0 of ' "$work/settling/report_vs.html" &&
    grep -q '<th>normal-damping</th>' "$work/settling/report_vs.html" ||
    fail "--vs: the damped run's differences are not shown"
echo "checked: --vs"

mkdir -p "$work/empty"
"$CASCADE" report "$work/empty" 2>"$work/empty.err"
status=$?
[ $status -eq 2 ] && grep -q "no summary.json" "$work/empty.err" || fail "an empty folder: status $status, $(cat "$work/empty.err")"

[ -n "$browser" ] && echo "browser: $browser (screenshots in $ARTEFACTS)" ||
    echo "SKIPPED: the browser checks (no chromium installed; .ci/setup --browser installs it)"
echo "$fails failed"
[ $fails -eq 0 ]
