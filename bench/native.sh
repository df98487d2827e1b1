#!/usr/bin/env bash
# Native benchmarks for `make bench`: BENCH_ROUNDS (3) rounds of the criterion suite
# benches/fmi.rs, each saved as baseline round<N> (target/criterion/<group>/<bench>/round<N>/),
# so that bench/report.py takes the median over rounds; then a perf profile of the two-FMU
# C-API loop and of the quadcore loop (bench/results/perf_*.txt) when perf works here.
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS=${BENCH_ROUNDS:-3}
mkdir -p bench/results target/bench
rm -rf target/criterion
for r in $(seq 1 "$ROUNDS"); do
    echo "== criterion round $r of $ROUNDS (load: $(cut -d' ' -f1-3 /proc/loadavg))"
    cargo bench --bench fmi -- --save-baseline "round$r" --noplot
done
BIN=$(cargo bench --bench fmi --no-run --message-format=json 2>/dev/null | python3 -c '
import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["target"]["name"] == "fmi":
        print(m["executable"])')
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
