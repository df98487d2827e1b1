#!/usr/bin/env bash
# Instructions per step of each route of bench/criterion/instructions.rs (and
# bench/criterion/container.rs),
# counted by valgrind's callgrind (repeatable, whatever else the machine runs): each route at N1
# and N2 steps, (Ir(N2) - Ir(N1)) / (N2 - N1).
# Usage: bench/instructions.sh [BINARY [CONTAINER]] > out.json. BINARY defaults to this tree's
# `instructions` bench executable (built here), CONTAINER (the loop_container/<law> routes,
# bench/criterion/container.rs) to this tree's `container` one when BINARY is defaulted too; given
# BINARY alone (an older tree's, bench/baseline.sh), those routes are left out.
set -euo pipefail
cd "$(dirname "$0")/.."
N1=${N1:-2000}
N2=${N2:-12000}
exe() {  # bench name -> this tree's executable (built here)
    cargo bench --bench "$1" --no-run --message-format=json 2>/dev/null | python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == sys.argv[1]:
        print(m["executable"])' "$1"
}
if [ $# -ge 1 ]; then
    BIN=$1
    CONTAINER=${2:-}
else
    BIN=$(exe instructions)
    CONTAINER=$(exe container)
fi
ROUTES="plant_core plant_fmi"
for law in cgnftsmc nftsmc pdeso pid; do
    ROUTES="$ROUTES controller_core/$law controller_fmi/$law loop_core/$law loop_fmi/$law"
done
CONTAINER_ROUTES=""
if [ -n "$CONTAINER" ]; then
    for law in cgnftsmc nftsmc pdeso pid; do
        CONTAINER_ROUTES="$CONTAINER_ROUTES loop_container/$law"
    done
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
count() {  # binary route steps -> total Ir of the run
    valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" "$1" "$2" "$3" >/dev/null 2>&1
    awk '/^summary:/ {print $2}' "$tmp/cg"
}
echo "{"
first=1
route() {  # binary route -> its line of the JSON
    local a b
    a=$(count "$1" "$2" "$N1")
    b=$(count "$1" "$2" "$N2")
    [ $first = 1 ] || echo ","
    first=0
    printf '  "%s": %s' "$2" "$(( (b - a) / (N2 - N1) ))"
}
for r in $ROUTES; do
    route "$BIN" "$r"
done
for r in $CONTAINER_ROUTES; do
    route "$CONTAINER" "$r"
done
echo
echo "}"
