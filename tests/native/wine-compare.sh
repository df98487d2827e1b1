#!/usr/bin/env bash
# make wine-test: the packaged win64 binary run, and compared with the linux64 one.
#
# Extracts binaries/win64/*.dll and binaries/linux64/*.so from target/fmu/QuadrotorController.fmu,
# QuadrotorPlant.fmu and QuadrotorSensor.fmu, builds the C host tests/native/fmu_smoke.c for win64
# (mingw-w64) and linux64 (gcc), runs its closed loop (plant -> sensor with pose noise ->
# controller -> plant) for each of the four control laws under Wine (headless, WINEPREFIX in
# target/wine/prefix) and natively, and fails unless every step's controller command, plant
# state and measured pose (the sensor's noise stream), every logger message and the exit status
# agree bit for bit. Then QuadrotorScenario alone on its random scenario (seeds 1-5, 40 s): every
# step's reference, the seeded draw, bit for bit. Then the four loops through the FMI 3.0 API of
# the same binaries (the FMI 3.0 FMUs ship them as x86_64-windows and x86_64-linux), against the
# FMI 2.0 trace bit for bit on both.
#
# Wine 8.0 (Debian 12) lacks bcryptprimitives.dll, which Rust's std imports; the test-only shim
# tests/native/bcryptprimitives_shim.c is built beside the host exe (README, "The win64 binary").
# Installs nothing (make wine-check, and make test's set-up, install mingw-w64 and Wine as
# root): needs gcc, x86_64-w64-mingw32-gcc, python3, and Debian's wine + wine64.
#
# env: WINE_TEST_STEPS (default 5000, h = 1 ms), WINE_TEST_LAWS (default "1 2 3 4"),
#      WINE_TEST_SEEDS (the random scenario's, default "1 2 3 4 5"; 40 000 steps each)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$PWD
OUT=target/wine
STEPS=${WINE_TEST_STEPS:-5000}
LAWS=${WINE_TEST_LAWS:-1 2 3 4}
SEEDS=${WINE_TEST_SEEDS:-1 2 3 4 5}
MODELS=(QuadrotorController QuadrotorPlant QuadrotorSensor QuadrotorScenario)
CFLAGS=(-O1 -Wall -Wextra -Werror)
LIMIT=(timeout 300)  # no run may hang CI (exit 124)

# shellcheck source=tests/native/compare-lib.sh
. tests/native/compare-lib.sh
fail() { echo "wine-test: $*" >&2; exit 1; }
need() { command -v "$1" >/dev/null || fail "$1 not found: $2"; }
need gcc "apt-get install gcc"
need x86_64-w64-mingw32-gcc "apt-get install gcc-mingw-w64-x86-64"
need x86_64-w64-mingw32-objdump "apt-get install binutils-mingw-w64-x86-64"
need python3 "apt-get install python3"
need wine "apt-get install --no-install-recommends wine wine64 (make wine-check does, as root)"
need wineserver "apt-get install --no-install-recommends wine wine64"
for m in "${MODELS[@]}"; do
    [ -f "target/fmu/$m.fmu" ] || fail "target/fmu/$m.fmu missing: run ./build-fmu first"
done

rm -rf "$OUT/bin" "$OUT/noshim" "$OUT/fmu" "$OUT/run"
mkdir -p "$OUT/bin" "$OUT/fmu" "$OUT/run"

# The shipped binaries, exactly as packaged. The shim must not be among them.
for m in "${MODELS[@]}"; do
    python3 - "target/fmu/$m.fmu" "$OUT/fmu/$m" <<'EOF'
import sys, zipfile
with zipfile.ZipFile(sys.argv[1]) as z:
    names = z.namelist()
    bad = [n for n in names if "bcryptprimitives" in n.lower()]
    if bad:
        sys.exit(f"wine-test: {sys.argv[1]} ships {bad}: the shim is test-only")
    z.extractall(sys.argv[2])
EOF
done
DLL_C=$OUT/fmu/QuadrotorController/binaries/win64/QuadrotorController.dll
DLL_P=$OUT/fmu/QuadrotorPlant/binaries/win64/QuadrotorPlant.dll
SO_C=$OUT/fmu/QuadrotorController/binaries/linux64/QuadrotorController.so
SO_P=$OUT/fmu/QuadrotorPlant/binaries/linux64/QuadrotorPlant.so
DLL_S=$OUT/fmu/QuadrotorSensor/binaries/win64/QuadrotorSensor.dll
SO_S=$OUT/fmu/QuadrotorSensor/binaries/linux64/QuadrotorSensor.so
DLL_R=$OUT/fmu/QuadrotorScenario/binaries/win64/QuadrotorScenario.dll
SO_R=$OUT/fmu/QuadrotorScenario/binaries/linux64/QuadrotorScenario.so
imports=$(x86_64-w64-mingw32-objdump -p "$DLL_C" | sed -n 's/^[[:space:]]*DLL Name: //p' | tr '\n' ' ')
echo "wine-test: the win64 DLL imports: $imports"
# Bit identity is expected because the math is the `libm` crate, compiled into both binaries
# (msvcrt's or mingw's and glibc's transcendental functions differ in the last bits). Say which
# C math functions the binaries define or import after all; the exact ones (sqrt, floor, ceil,
# round, trunc, fmod, fma: correctly rounded by definition) cannot differ.
MATH='^(a?(sin|cos|tan)h?|atan2|exp(2|m1)?|log(2|10|1p)?|pow|sqrt|cbrt|hypot|fmod|fma|floor|ceil|round|trunc)f?$'
crt_math=$( { for f in "$DLL_C" "$DLL_P" "$DLL_S" "$DLL_R"; do x86_64-w64-mingw32-nm "$f" | awk -v f="${f##*/}" '{print $NF, f}'; done
             for f in "$SO_C" "$SO_P" "$SO_S" "$SO_R"; do nm "$f" | awk -v f="${f##*/}" '{sub(/@.*/, "", $NF); print $NF, f}'; done; } |
           awk -v re="$MATH" '$1 ~ re {print $1 " (" $2 ")"}' | sort -u | paste -sd ' ' || true)
echo "wine-test: C math functions in the eight binaries: ${crt_math:-none}"

# The host for both platforms; the shim beside the exe, where the loader looks first.
# __USE_MINGW_ANSI_STDIO: mingw's C99 printf for the %.17g summary (the trace is printed as bits).
x86_64-w64-mingw32-gcc "${CFLAGS[@]}" -shared -o "$OUT/bin/bcryptprimitives.dll" \
    tests/native/bcryptprimitives_shim.c -lbcrypt
x86_64-w64-mingw32-gcc "${CFLAGS[@]}" -D__USE_MINGW_ANSI_STDIO=1 -o "$OUT/bin/fmu_smoke.exe" \
    tests/native/fmu_smoke.c
gcc "${CFLAGS[@]}" -o "$OUT/bin/fmu_smoke" tests/native/fmu_smoke.c -ldl

# Headless Wine: no display, no Mono/Gecko prompts, no debug chatter, a prefix of our own.
export WINEPREFIX=$ROOT/$OUT/prefix WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
unset DISPLAY WAYLAND_DISPLAY
echo "wine-test: $(wine --version), Debian package $(dpkg-query -W -f '${Version}' wine 2>/dev/null || echo '?')"
if [ ! -f "$WINEPREFIX/system.reg" ]; then
    t0=$EPOCHREALTIME
    "${LIMIT[@]}" wineboot -i >/dev/null 2>&1 || true
    "${LIMIT[@]}" wineserver -w
    [ -f "$WINEPREFIX/system.reg" ] || fail "wineboot did not create $WINEPREFIX"
    echo "wine-test: new prefix $OUT/prefix, wineboot $(elapsed "$t0" 1) s"
fi
[ "$(readlink "$WINEPREFIX/dosdevices/z:")" = "/" ] || fail "$WINEPREFIX/dosdevices/z: is not /"
winpath() { local p; p=$(realpath "$1"); echo "Z:${p//\//\\}"; }

# Without the shim (the exe alone in a directory of its own): does this Wine load the DLL?
mkdir -p "$OUT/noshim"
cp "$OUT/bin/fmu_smoke.exe" "$OUT/noshim/"
if "${LIMIT[@]}" wine "$OUT/noshim/fmu_smoke.exe" "$(winpath "$DLL_C")" "$(winpath "$DLL_P")" 1 >/dev/null 2>"$OUT/run/noshim.err"; then
    echo "wine-test: this Wine loads the DLL without the shim (it has its own bcryptprimitives.dll)"
elif grep -q '^cannot load' "$OUT/run/noshim.err"; then
    echo "wine-test: without the shim this Wine cannot load the DLL; with it beside the exe:"
else
    fail "the exe alone failed otherwise: $(tail -1 "$OUT/run/noshim.err")"
fi

# `wine_host OUT ERR ARG...`: the host exe under Wine, stdout to OUT and stderr to ERR, with the
# \r\n line ends of Wine's console output made \n.
wine_host() {
    local out=$1 err=$2
    shift 2
    "${LIMIT[@]}" wine "$OUT/bin/fmu_smoke.exe" "$@" >"$out.raw" 2>"$err.raw"
    local rc=$?
    tr -d '\r' <"$out.raw" >"$out"
    tr -d '\r' <"$err.raw" >"$err"
    return $rc
}
W_C=$(winpath "$DLL_C") W_P=$(winpath "$DLL_P") W_S=$(winpath "$DLL_S") W_R=$(winpath "$DLL_R")
other_loop() { wine_host "$2" "$3" "$W_C" "$W_P" "$STEPS" "$1" trace "$W_S"; }
other_loop3() { wine_host "$2" "$3" fmi3 "$W_C" "$W_P" "$STEPS" "$1" trace "$W_S"; }
other_scenario() { wine_host "$2" "$3" scenario "$W_R" 40000 "$1"; }
TAG=wine-test OTHER="win64 under Wine"
if compare_all; then status=0; else status=1; fi
compare_fmi3 || status=1
"${LIMIT[@]}" wineserver -w
exit $status
