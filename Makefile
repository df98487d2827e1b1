# Quadrotor CGNFTSMC FMUs. Two entry points (README quick start):
#   make paper   set up, build the FMUs, run the paper's four-controller comparison
#   make test    set up, build the FMUs, run every test
# Set-up is idempotent: rustup targets, Debian's mingw-w64 (for the win64 binary, via apt-get
# when missing), a Python venv in .venv with the pinned requirements.

VENV    := .venv
PY      := $(VENV)/bin/python
EMBEDDED_TARGET := thumbv7em-none-eabihf
FMUS    := target/fmu/QuadrotorController.fmu target/fmu/QuadrotorPlant.fmu target/fmu/QuadrotorScenario.fmu
LINUX_SO := target/x86_64-unknown-linux-gnu/release/libquadrotor_fmu.so
FUZZ_BIN := target/release/fuzz-fmi
FUZZ_SECONDS ?= 1200
FUZZ_SEED    ?= 1

.PHONY: paper test setup toolchain venv fmu embedded lint rust-test python-test xml clean \
        fuzz-build fuzz-smoke fuzz memcheck bench bench-fmu

paper: setup fmu
	$(PY) -m quadfmu paper

test: setup lint rust-test embedded fmu memcheck fuzz-smoke python-test

setup: toolchain venv

toolchain:
	rustup target add $(EMBEDDED_TARGET) x86_64-pc-windows-gnu
	command -v x86_64-w64-mingw32-gcc >/dev/null || \
	  { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y gcc-mingw-w64-x86-64; }
	command -v valgrind >/dev/null || \
	  { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y valgrind; }

venv: $(VENV)/.installed

$(VENV)/.installed: requirements.txt python/pyproject.toml
	python3 -m venv $(VENV)
	$(PY) -m pip install --quiet -r requirements.txt
	$(PY) -m pip install --quiet --no-deps -e python
	touch $@

fmu:
	./build-fmu

# The control laws and the plant, built without std for a flight board.
embedded:
	cargo build -p quadcore --release --target $(EMBEDDED_TARGET)

lint:
	cargo fmt --all --check
	cargo clippy --workspace --all-targets --all-features -- -D warnings
	cargo clippy -p quadrotor-fmu --lib -- -D warnings  # the shipped binary's feature set

rust-test:
	cargo test --workspace --all-features
	cargo test --all-features --benches  # each native benchmark once, tiny sizes (smoke)
	cargo build --release --bin quadsim

python-test: venv fmu bench-fmu
	$(PY) -m pytest -q tests/python

# docs/RELIABILITY.md. The stable fuzzer over the exported C API (src/bin/fuzz-fmi.rs), every
# model of the library, from the committed seed corpus fuzz/corpus/.
fuzz-build:
	cargo build --release --features fuzz --bin fuzz-fmi

# About a minute, fixed seed (part of make test).
fuzz-smoke: fuzz-build
	$(FUZZ_BIN) --seconds 60 --seed 1 --corpus fuzz/corpus

# The long run: make fuzz FUZZ_SECONDS=1200 FUZZ_SEED=7; inputs that reach new coverage are
# kept in target/fuzz/new-corpus (fold them in with fuzz-fmi --minimize).
fuzz: fuzz-build
	$(FUZZ_BIN) --seconds $(FUZZ_SECONDS) --seed $(FUZZ_SEED) --corpus fuzz/corpus \
	  --save-corpus target/fuzz/new-corpus

# 100 instances of each shipped FMU, full lifecycle with FMU state get/set/serialize, driven
# from C (tests/native/fmu_memcheck.c) on the shipped linux64 binary under valgrind memcheck:
# any invalid access or leak fails.
memcheck: fmu
	gcc -O1 -g -Wall -Wextra -Werror -o target/fmu_memcheck tests/native/fmu_memcheck.c -ldl -lm
	valgrind --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect,possible \
	  --errors-for-leak-kinds=definite,indirect,possible \
	  target/fmu_memcheck $(LINUX_SO) 100 200 modelDescription/QuadrotorController.xml \
	  modelDescription/QuadrotorPlant.xml modelDescription/QuadrotorScenario.xml

# BENCHMARKS.md: native (criterion, BENCH_ROUNDS rounds) and Python benchmarks (interleaved),
# profiles, then bench/results/*.json, bench/results/summary.md and docs/img/bench_*.png.
# Not part of `make test` (about 20 minutes); the smoke versions are (cargo test --benches,
# tests/python/test_bench.py).
BENCH_DIR    := target/bench
BENCH_ROUNDS ?= 3
bench: setup fmu bench-fmu
	command -v perf >/dev/null || { apt-get update && DEBIAN_FRONTEND=noninteractive \
	  apt-get install -y linux-perf; } || echo "no perf: the native profile is skipped"
	cargo build --release --bin quadsim
	BENCH_ROUNDS=$(BENCH_ROUNDS) bench/native.sh
	$(PY) bench/pybench.py
	$(PY) bench/profile_loop.py
	$(PY) bench/report.py

# The floor of the Python benchmarks, target/bench/fmu/Passthrough.fmu (feature bench-models),
# built apart from the shipped binaries and packaged as they are.
bench-fmu:
	cargo build --release --lib --features bench-models --target x86_64-unknown-linux-gnu \
	  --target-dir $(BENCH_DIR)/build
	cargo build --release --lib --features bench-models --target x86_64-pc-windows-gnu \
	  --target-dir $(BENCH_DIR)/build
	cargo run --release --features tools,bench-models --target-dir $(BENCH_DIR)/build \
	  --bin package-fmu -- --bench-models \
	  --linux64 $(BENCH_DIR)/build/x86_64-unknown-linux-gnu/release/libquadrotor_fmu.so \
	  --win64 $(BENCH_DIR)/build/x86_64-pc-windows-gnu/release/quadrotor_fmu.dll \
	  --out $(BENCH_DIR)/fmu

# Regenerate modelDescription/*.xml from the variable tables.
xml:
	cargo run --quiet --features tools --bin gen-xml

clean:
	cargo clean
	rm -rf $(VENV) results
