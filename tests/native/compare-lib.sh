# Sourced by wine-compare.sh (win64 under Wine) and aarch64-compare.sh (aarch64 under qemu-user):
# the C host tests/native/fmu_smoke.c on the x86-64 linux64 binaries against the same host on
# another platform's binaries, bit for bit.
#
# The caller sets OUT (its directory under target/), STEPS, LAWS, SEEDS, TAG (the prefix of its
# messages), OTHER (the other platform's name), LIMIT (the timeout command, an array), the linux64
# host $OUT/bin/fmu_smoke and libraries SO_C SO_P SO_S SO_R (controller, plant, sensor, scenario),
# and defines
#   other_loop LAW OUT ERR        fmu_smoke <controller> <plant> $STEPS LAW trace <sensor> on the
#                                 other platform, stdout to OUT and stderr to ERR (as text with
#                                 \n line ends); returns its exit status
#   other_scenario SEED OUT ERR   fmu_smoke scenario <scenario> 40000 SEED, the same way
#   other_loop3 LAW OUT ERR       the same loop through the FMI 3.0 API (fmu_smoke fmi3 ...)
# then calls compare_all, which runs the closed loop for each law in LAWS (every step's command,
# plant state and measured pose, every logger message, the exit status) and the random scenario
# for each seed in SEEDS (40 s of its reference) on both, prints one line per comparison and
# returns non-zero unless all agree; then compare_fmi3, which runs each law's loop through the
# FMI 3.0 API of the same binaries on both (the FMI 3.0 FMUs ship them) and fails unless both
# print compare_all's linux64 FMI 2.0 trace bit for bit and the same logger messages.

elapsed() { awk -v a="$1" -v b="$EPOCHREALTIME" -v d="$2" 'BEGIN { printf "%.*f", d, b - a }'; }

compare_all() {
    local passed=0 failed=0 law seed r what rc_linux rc_other secs rows n
    mkdir -p "$OUT/run"
    for law in $LAWS; do
        r=$OUT/run/law$law
        what="law $law, $STEPS steps"
        set +e
        "${LIMIT[@]}" "$OUT/bin/fmu_smoke" "$SO_C" "$SO_P" "$STEPS" "$law" trace "$SO_S" >"$r.linux.out" 2>"$r.linux.err"
        rc_linux=$?
        t0=$EPOCHREALTIME
        other_loop "$law" "$r.other.out" "$r.other.err"
        rc_other=$?
        secs=$(elapsed "$t0" 2)
        set -e
        if [ "$rc_linux" -ne 0 ]; then
            echo "FAILED $what: the linux64 run exited $rc_linux:"; tail -3 "$r.linux.err"; failed=$((failed + 1)); continue
        fi
        if [ "$rc_other" -ne 0 ]; then
            echo "FAILED $what: the $OTHER run exited $rc_other:"; tail -3 "$r.other.err"; failed=$((failed + 1)); continue
        fi
        rows=$(grep -c '^[0-9]' "$r.linux.out")
        [ "$rows" -eq "$STEPS" ] || { echo "FAILED $what: $rows trace rows"; failed=$((failed + 1)); continue; }
        if ! cmp -s "$r.linux.out" "$r.other.out"; then
            n=$(diff "$r.linux.out" "$r.other.out" | grep -c '^<' || true)
            echo "FAILED $what: $n of $((rows + 2)) lines differ; first (linux64 <, $OTHER >):"
            diff "$r.linux.out" "$r.other.out" | head -4 || true
            failed=$((failed + 1)); continue
        fi
        if ! cmp -s "$r.linux.err" "$r.other.err"; then
            echo "FAILED $what: the logger messages differ (linux64 <, $OTHER >):"
            diff "$r.linux.err" "$r.other.err" | head -6 || true
            failed=$((failed + 1)); continue
        fi
        echo "ok     $what: $OTHER = linux64 bit for bit ($((rows * 28)) doubles," \
             "$(wc -l <"$r.linux.err") logger messages; $OTHER run ${secs} s)"
        echo "       $(grep '^ise' "$r.linux.out")"
        echo "       $(grep '^final' "$r.linux.out" | cut -d' ' -f1-4) ..."
        passed=$((passed + 1))
    done
    for seed in $SEEDS; do
        r=$OUT/run/random$seed
        what="random scenario, seed $seed, 40000 steps"
        set +e
        "${LIMIT[@]}" "$OUT/bin/fmu_smoke" scenario "$SO_R" 40000 "$seed" >"$r.linux.out" 2>"$r.linux.err"
        rc_linux=$?
        other_scenario "$seed" "$r.other.out" "$r.other.err"
        rc_other=$?
        set -e
        if [ "$rc_linux" -ne 0 ] || [ "$rc_other" -ne 0 ]; then
            echo "FAILED $what: exit $rc_linux (linux64), $rc_other ($OTHER)"; tail -2 "$r.linux.err" "$r.other.err"
            failed=$((failed + 1)); continue
        fi
        rows=$(grep -c '^[0-9]' "$r.linux.out")
        if [ "$rows" -ne 40001 ] || ! cmp -s "$r.linux.out" "$r.other.out"; then
            echo "FAILED $what: $rows rows; first difference (linux64 <, $OTHER >):"
            diff "$r.linux.out" "$r.other.out" | head -4 || true
            failed=$((failed + 1)); continue
        fi
        echo "ok     $what: $OTHER = linux64 bit for bit ($((rows * 4)) doubles)"
        passed=$((passed + 1))
    done
    echo "$TAG: $passed passed, $failed failed"
    [ "$failed" -eq 0 ]
}

compare_fmi3() {
    local passed=0 failed=0 law r what rc_linux rc_other
    for law in $LAWS; do
        r=$OUT/run/law$law
        what="law $law, $STEPS steps, FMI 3.0 API"
        set +e
        "${LIMIT[@]}" "$OUT/bin/fmu_smoke" fmi3 "$SO_C" "$SO_P" "$STEPS" "$law" trace "$SO_S" \
            >"$r.fmi3.linux.out" 2>"$r.fmi3.linux.err"
        rc_linux=$?
        other_loop3 "$law" "$r.fmi3.other.out" "$r.fmi3.other.err"
        rc_other=$?
        set -e
        if [ "$rc_linux" -ne 0 ] || [ "$rc_other" -ne 0 ]; then
            echo "FAILED $what: exit $rc_linux (linux64), $rc_other ($OTHER)"
            tail -2 "$r.fmi3.linux.err" "$r.fmi3.other.err"; failed=$((failed + 1)); continue
        fi
        if ! cmp -s "$r.fmi3.linux.out" "$r.linux.out"; then
            echo "FAILED $what: linux64's FMI 3.0 trace is not its FMI 2.0 trace (FMI 2.0 <, FMI 3.0 >):"
            diff "$r.linux.out" "$r.fmi3.linux.out" | head -4 || true; failed=$((failed + 1)); continue
        fi
        if ! cmp -s "$r.fmi3.other.out" "$r.linux.out"; then
            echo "FAILED $what: the $OTHER FMI 3.0 trace is not linux64's (linux64 <, $OTHER >):"
            diff "$r.linux.out" "$r.fmi3.other.out" | head -4 || true; failed=$((failed + 1)); continue
        fi
        if ! cmp -s "$r.fmi3.linux.err" "$r.fmi3.other.err"; then
            echo "FAILED $what: the logger messages differ (linux64 <, $OTHER >):"
            diff "$r.fmi3.linux.err" "$r.fmi3.other.err" | head -6 || true; failed=$((failed + 1)); continue
        fi
        echo "ok     $what: $OTHER = linux64 = the FMI 2.0 trace bit for bit" \
             "($(wc -l <"$r.fmi3.linux.err") logger messages)"
        passed=$((passed + 1))
    done
    echo "$TAG: FMI 3.0 API: $passed passed, $failed failed"
    [ "$failed" -eq 0 ]
}
