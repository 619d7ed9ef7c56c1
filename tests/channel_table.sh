#!/bin/bash
# One table of ledger channels (core/ledger/ledger_channels.hpp):
# 1. the contract's table (cases/INTERFACE.md, between the markers) is the program's own,
#    `cascade channels --markdown`;
# 2. every channel is named once in code: outside the table, a channel's name (or its _pp or _pw
#    part) stands in C++ source only as channel_name("...") (checked against the table by the
#    compiler), or on a line that says it is "not a ledger channel" (another quantity's key).
set -u
cascade=${1:?path to cascade}; contract=${2:?path to cases/INTERFACE.md}
source_root=$(cd "$(dirname "$contract")/.." && pwd)
fails=0
expected=$(sed -n '/^<!-- cascade channels --markdown -->$/,/^<!-- end -->$/p' "$contract" | sed '1d;$d')
actual=$("$cascade" channels --markdown) || { echo "FAIL: cascade channels --markdown exited with $?"; exit 1; }
if [ "$expected" != "$actual" ]; then
    echo "FAIL: the table in $contract differs from 'cascade channels --markdown':"
    diff <(echo "$expected") <(echo "$actual")
    fails=$((fails+1))
else
    echo "ok: the contract's channel table is the program's ($(echo "$actual" | wc -l) lines)"
fi
channels=$("$cascade" channels | awk '{print $1}')
[ "$(echo "$channels" | wc -l)" -gt 10 ] || { echo "FAIL: cascade channels listed too few channels"; exit 1; }
cd "$source_root" || exit 1
sources=$(git ls-files 'core/*.cpp' 'core/*.hpp' 'cases/*.cpp' 'cases/*.hpp' 'verify/*.cpp' 'verify/*.hpp' 2>/dev/null ||
          find core cases verify -name '*.[ch]pp')
named_elsewhere=0
for channel in $channels; do
    # shellcheck disable=SC2086
    hits=$(grep -nE "\"${channel}(_pp|_pw)?\"" $sources | grep -v '^core/ledger/ledger_channels.hpp:' |
           sed -E "s/channel_name\(\"${channel}\"\)//g" | grep -E "\"${channel}(_pp|_pw)?\"" | grep -v 'not a ledger channel')
    if [ -n "$hits" ]; then
        echo "FAIL: channel $channel is spelled outside the table (write channel_name(\"$channel\")):"
        echo "$hits"
        named_elsewhere=$((named_elsewhere+1))
    fi
done
if [ $named_elsewhere -eq 0 ]; then
    echo "ok: each of the $(echo "$channels" | wc -l) channels is named once in code (the table; elsewhere channel_name)"
else
    fails=$((fails+1))
fi
exit $((fails > 0))
