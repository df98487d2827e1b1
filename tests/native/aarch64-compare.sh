#!/usr/bin/env bash
# make aarch64-test: the controller, plant, sensor and scenario built for aarch64 Linux
# (aarch64-unknown-linux-gnu, linked by Debian's gcc-aarch64-linux-gnu: .cargo/config.toml), run
# under qemu-user (Debian's qemu-user-static, against the cross libc in /usr/aarch64-linux-gnu)
# by the C host tests/native/fmu_smoke.c built for aarch64, and compared bit for bit with the
# same host on the packaged linux64 binaries: the closed loop (plant -> sensor with pose noise ->
# controller -> plant) for each of the four laws, every step's command, plant state and measured
# pose, every logger message and the exit status; then QuadrotorScenario alone on its random
# scenario (seeds 1-5, 40 s); then the four loops again through the FMI 3.0 API on both
# platforms, against the FMI 2.0 trace.
#
# FMI 2.0 names no aarch64 platform (binaries/linux64 is x86-64 to every importer), so the FMI 2.0
# FMUs do not carry this library; the FMI 3.0 FMUs do (binaries/aarch64-linux, ./build-fmu).
# The library is built here, in target/aarch64-unknown-linux-gnu/release/libquadrotor_fmu.so:
# one library holds every model, found by its GUID at fmi2Instantiate, as in each FMU.
# Installs nothing (make aarch64-check, and make test's set-up, install the cross toolchain and
# qemu-user-static as root; rustup target add aarch64-unknown-linux-gnu).
#
# env: AARCH64_TEST_STEPS (default 5000, h = 1 ms), AARCH64_TEST_LAWS (default "1 2 3 4"),
#      AARCH64_TEST_SEEDS (the random scenario's, default "1 2 3 4 5"; 40 000 steps each)
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=target/aarch64-test
STEPS=${AARCH64_TEST_STEPS:-5000}
LAWS=${AARCH64_TEST_LAWS:-1 2 3 4}
SEEDS=${AARCH64_TEST_SEEDS:-1 2 3 4 5}
TARGET=aarch64-unknown-linux-gnu
SYSROOT=/usr/aarch64-linux-gnu
MODELS=(QuadrotorController QuadrotorPlant QuadrotorSensor QuadrotorScenario)
CFLAGS=(-O1 -Wall -Wextra -Werror)
LIMIT=(timeout 600)  # no run may hang CI (exit 124)

# shellcheck source=tests/native/compare-lib.sh
. tests/native/compare-lib.sh
fail() { echo "aarch64-test: $*" >&2; exit 1; }
need() { command -v "$1" >/dev/null || fail "$1 not found: $2"; }
need gcc "apt-get install gcc"
need aarch64-linux-gnu-gcc "apt-get install gcc-aarch64-linux-gnu libc6-dev-arm64-cross (make aarch64-check does, as root)"
need qemu-aarch64-static "apt-get install qemu-user-static"
need python3 "apt-get install python3"
[ -f "$SYSROOT/lib/crt1.o" ] || fail "$SYSROOT/lib/crt1.o missing: apt-get install libc6-dev-arm64-cross"
for m in "${MODELS[@]}"; do
    [ -f "target/fmu/$m.fmu" ] || fail "target/fmu/$m.fmu missing: run ./build-fmu first"
done

rm -rf "$OUT"
mkdir -p "$OUT/bin" "$OUT/fmu" "$OUT/run"
# The linux64 side: the binaries exactly as packaged.
for m in "${MODELS[@]}"; do
    python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' \
        "target/fmu/$m.fmu" "$OUT/fmu/$m"
done
SO_C=$OUT/fmu/QuadrotorController/binaries/linux64/QuadrotorController.so
SO_P=$OUT/fmu/QuadrotorPlant/binaries/linux64/QuadrotorPlant.so
SO_S=$OUT/fmu/QuadrotorSensor/binaries/linux64/QuadrotorSensor.so
SO_R=$OUT/fmu/QuadrotorScenario/binaries/linux64/QuadrotorScenario.so

# The aarch64 side: the same crate, the same release profile, the cross linker.
cargo build --release --lib --target "$TARGET"
ARM=target/$TARGET/release/libquadrotor_fmu.so
echo "aarch64-test: $ARM: $(aarch64-linux-gnu-readelf -h "$ARM" | sed -n 's/^ *Machine: *//p')"
echo "aarch64-test: $(qemu-aarch64-static --version | head -1), Debian package" \
     "$(dpkg-query -W -f '${Version}' qemu-user-static 2>/dev/null || echo '?')"
# Bit identity is expected because the math is the `libm` crate, compiled into both binaries, and
# neither fuses a*b+c (Rust never contracts floating-point expressions, and the source calls no
# mul_add). Say which C math functions the binaries define or import
# after all; the exact ones (sqrt, floor, ceil, round, trunc, fmod, fma) cannot differ.
MATH='^(a?(sin|cos|tan)h?|atan2|exp(2|m1)?|log(2|10|1p)?|pow|sqrt|cbrt|hypot|fmod|fma|floor|ceil|round|trunc)f?$'
crt_math=$( { aarch64-linux-gnu-nm "$ARM" | awk '{sub(/@.*/, "", $NF); print $NF " (aarch64)"}'
             nm "$SO_C" | awk '{sub(/@.*/, "", $NF); print $NF " (linux64)"}'; } |
           awk -v re="$MATH" '$1 ~ re {print $1 " (" $2 ")"}' | sort -u | paste -sd ' ' || true)
echo "aarch64-test: C math functions in the two libraries: ${crt_math:-none}"

gcc "${CFLAGS[@]}" -o "$OUT/bin/fmu_smoke" tests/native/fmu_smoke.c -ldl
aarch64-linux-gnu-gcc "${CFLAGS[@]}" -o "$OUT/bin/fmu_smoke.aarch64" tests/native/fmu_smoke.c -ldl
QEMU=("${LIMIT[@]}" qemu-aarch64-static -L "$SYSROOT" "$OUT/bin/fmu_smoke.aarch64")
other_loop() { "${QEMU[@]}" "$ARM" "$ARM" "$STEPS" "$1" trace "$ARM" >"$2" 2>"$3"; }
other_scenario() { "${QEMU[@]}" scenario "$ARM" 40000 "$1" >"$2" 2>"$3"; }
TAG=aarch64-test OTHER="aarch64 under qemu-user"
status=0
compare_all || status=1

other_loop3() { "${QEMU[@]}" fmi3 "$ARM" "$ARM" "$STEPS" "$1" trace "$ARM" >"$2" 2>"$3"; }
compare_fmi3 || status=1
exit "$status"
