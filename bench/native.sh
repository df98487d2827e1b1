#!/usr/bin/env bash
# Native benchmarks for `make bench`: BENCH_ROUNDS (3) rounds of the criterion suite
# bench/criterion/fmi.rs, each saved as baseline round<N> (target/criterion/<group>/<bench>/round<N>/),
# so that bench/report.py takes the median over rounds. When bench/baseline.sh has built the
# "before" commit (target/bench/baseline/bin/fmi), each round runs its suite too, just before
# ours (into target/bench/baseline/criterion): before and after at the same load. Then the
# instructions per step of both (bench/instructions.sh, callgrind: bench/results/instructions.json)
# and a perf profile of the two-FMU C-API loop and of the quadcore loop (bench/results/perf_*.txt)
# when perf works here.
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS=${BENCH_ROUNDS:-3}
BASE_BIN=target/bench/baseline/bin
mkdir -p bench/results target/bench
rm -rf target/criterion target/bench/baseline/criterion
exe() {  # bench name -> this tree's executable
    cargo bench --bench "$1" --no-run --message-format=json 2>/dev/null | python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == sys.argv[1]:
        print(m["executable"])' "$1"
}
cargo bench --bench fmi --no-run --quiet
cargo bench --bench instructions --no-run --quiet
cargo bench --bench container --no-run --quiet
BIN=$(exe fmi)
for r in $(seq 1 "$ROUNDS"); do
    if [ -x "$BASE_BIN/fmi" ]; then
        echo "== criterion round $r of $ROUNDS, before (load: $(cut -d' ' -f1-3 /proc/loadavg))"
        CRITERION_HOME=target/bench/baseline/criterion "$BASE_BIN/fmi" --bench --save-baseline "round$r" --noplot
    fi
    echo "== criterion round $r of $ROUNDS (load: $(cut -d' ' -f1-3 /proc/loadavg))"
    "$BIN" --bench --save-baseline "round$r" --noplot
done
if command -v valgrind >/dev/null; then
    {
        echo "{\"after\": $(bench/instructions.sh "$(exe instructions)" "$(exe container)")"
        [ ! -x "$BASE_BIN/instructions" ] || echo ", \"before\": $(bench/instructions.sh "$BASE_BIN/instructions")"
        echo "}"
    } > bench/results/instructions.json
    echo "wrote bench/results/instructions.json"
else
    echo "valgrind unavailable: no instruction counts" >&2
fi
if command -v perf >/dev/null && perf record -o /dev/null -e cpu-clock -- true 2>/dev/null; then
    for b in paper_loop/fmi_2fmu paper_loop/core; do
        out=bench/results/perf_$(basename "$b").txt
        perf record -q -e cpu-clock -F 2000 -g -o target/bench/perf.data -- \
            "$BIN" --bench --profile-time 5 "^${b}\$" >/dev/null 2>&1
        perf report -i target/bench/perf.data --stdio --no-children --sort dso,symbol \
            --percent-limit 0.5 -g none 2>/dev/null | grep -v '^$' > "$out"
        echo "wrote $out"
    done
else
    echo "perf unavailable: no native profile" >&2
fi
