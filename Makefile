# Quadrotor CGNFTSMC FMUs. Two entry points (README quick start):
#   make paper   build what this machine can (linux64; win64 too when mingw-w64 is installed,
#                else it says it skipped it) and run the paper's four-controller comparison.
#                Needs no root: only a Python venv in .venv with the pinned requirements.
#   make test    set up, build the FMUs for linux64 and win64, run every test. Set-up is
#                idempotent and all of it is here (.ci/run only calls make test): the Debian
#                packages of SYSTEM_NEEDS (installed with apt-get when missing and run as root;
#                otherwise make test fails saying what to install), the rustup targets, the venv,
#                mdBook (make docs).
#   make docs    the docs book, docs/book -> target/book (installs the pinned mdBook if needed).

VENV    := .venv
PY      := $(VENV)/bin/python
EMBEDDED_TARGET := thumbv7em-none-eabihf
FMUS    := target/fmu/QuadrotorController.fmu target/fmu/QuadrotorPlant.fmu target/fmu/QuadrotorScenario.fmu \
           target/fmu/QuadrotorSensor.fmu
LINUX_SO := target/x86_64-unknown-linux-gnu/release/libquadrotor_fmu.so
FUZZ_BIN := target/release/fuzz-fmi
FUZZ_SECONDS ?= 1200
FUZZ_SEED    ?= 1

.PHONY: dist paper test setup system toolchain venv fmu embedded lint rust-test python-test xml clean \
        docs mdbook fuzz-build fuzz-smoke fuzz memcheck wine-check wine-test aarch64-check aarch64-test \
        bench bench-fmu pil pil-setup pil-f32 fmucheck

paper: venv
	./build-fmu --platforms auto
	$(PY) -m quadfmu paper

# The installable set: dist/quadfmu-<version>-py3-none-any.whl carrying the FMUs, the gains sets
# and the vehicle presets (pip install it anywhere: quadfmu run, quadfmu.run), and beside it the
# FMUs, the SSP and the .ssv sets, with SHA256SUMS (scripts/build_dist.py).
dist: venv
	./build-fmu --platforms auto
	$(PY) scripts/build_dist.py --out dist

# The no_std build of quadcore for the flight board (make embedded) is in pil: the firmware builds
# quadcore without std for $(EMBEDDED_TARGET), as make embedded does, and runs it.
test: setup lint rust-test pil fmu memcheck wine-test aarch64-test fuzz-smoke python-test

setup: system toolchain venv mdbook

# The system packages make test needs that a bare Debian 12 image lacks: the one list of them
# (.ci/run installs none), as COMMAND=DEBIAN-PACKAGE. Everything else make test runs is on the
# bare image (tests/bare-image-commands.txt); tests/python/test_setup.py checks that every
# command it runs is in one of the two.
# The win64 FMU binary (cargo's linker for x86_64-pc-windows-gnu, .cargo/config.toml; make paper
# does without) and wine-test's host exe and its look at the DLL's imports and symbols.
MINGW_NEEDS := x86_64-w64-mingw32-gcc=gcc-mingw-w64-x86-64 \
               x86_64-w64-mingw32-objdump=binutils-mingw-w64-x86-64 \
               x86_64-w64-mingw32-nm=binutils-mingw-w64-x86-64
# make memcheck (on the bare image too).
VALGRIND_NEEDS := valgrind=valgrind
# make wine-test: Debian 12's Wine 8.0, 64-bit only (wine64 has no command of its own on PATH),
# without the X/audio/font recommends.
WINE_NEEDS := wine=wine wineserver=wine wineboot=wine /usr/lib/wine/wine64=wine64
# make pil: the emulated Cortex-M4F board (QEMU's mps2-an386).
QEMU_NEEDS := qemu-system-arm=qemu-system-arm
# make aarch64-test: Debian's cross toolchain for aarch64 Linux (its C library's development files
# come as a Recommends, so named by a file of theirs) and qemu-user for the aarch64 host.
AARCH64_NEEDS := aarch64-linux-gnu-gcc=gcc-aarch64-linux-gnu aarch64-linux-gnu-nm=binutils-aarch64-linux-gnu \
                 aarch64-linux-gnu-readelf=binutils-aarch64-linux-gnu \
                 /usr/aarch64-linux-gnu/lib/crt1.o=libc6-dev-arm64-cross qemu-aarch64-static=qemu-user-static
# tests/python/test_fmi_import.py: rust-fmi's importer (crates/fmi-import-check) generates its
# FMI bindings with bindgen, which loads libclang.
LIBCLANG_NEEDS := /usr/lib/llvm-14/lib/libclang.so=libclang-dev
SYSTEM_NEEDS := $(MINGW_NEEDS) $(VALGRIND_NEEDS) $(WINE_NEEDS) $(QEMU_NEEDS) $(AARCH64_NEEDS) \
                $(LIBCLANG_NEEDS)

# `require NEEDS` (COMMAND=PACKAGE words; a COMMAND that is an absolute path is a file that must
# exist): does nothing when every command is there. Else, as
# root with apt-get, installs the packages of the missing commands, all at once (one apt-get
# update, one apt-get install, without recommends; waiting for another apt's lock), then looks
# for the commands again; otherwise fails, naming the commands and what to install.
define require
	@missing() { for n in $(1); do c="$${n%%=*}"; \
	  case "$$c" in /*) [ -e "$$c" ] ;; *) command -v "$$c" >/dev/null ;; esac || echo "$$n"; done; }; \
	cmds() { missing | sed 's/=.*//' | paste -sd' '; }; \
	[ -n "$$(missing)" ] || exit 0; \
	cmds=$$(cmds); pkgs=$$(missing | sed 's/^[^=]*=//' | sort -u | paste -sd' '); \
	if [ "$$(id -u)" != 0 ] || ! command -v apt-get >/dev/null; then \
	  echo "make: missing: $$cmds, which make test needs. Run it as root (it installs them" \
	       "with apt-get), or install them: apt-get install --no-install-recommends $$pkgs" >&2; \
	  exit 1; \
	fi; \
	echo "make: installing $$pkgs (for $$cmds; apt-get, without recommends)"; \
	apt-get -o DPkg::Lock::Timeout=600 update -q && \
	  DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 install -y -q \
	    --no-install-recommends $$pkgs || exit 1; \
	[ -z "$$(missing)" ] || \
	  { echo "make: still missing after apt-get install $$pkgs: $$(cmds)" >&2; exit 1; }
endef

system:
	$(call require,$(SYSTEM_NEEDS))

toolchain:
	rustup target add $(EMBEDDED_TARGET) x86_64-pc-windows-gnu aarch64-unknown-linux-gnu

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

# Processor-in-the-loop (BENCHMARKS.md, "On the flight board"): the firmware crates/pil-firmware
# (its own workspace, thumbv7em-none-eabihf: linted, its record format unit-tested on the host,
# built), then python/quadfmu/interop/pil.py: the paper scenario, 3 s at 1 kHz, for each of the four
# laws through the fmpy loop over the linux64 FMUs (target/pil/fmu), the controller's inputs
# recorded, run on QEMU's mps2-an386 under -icount, every output compared bit for bit with the
# FMU's; instructions per step in target/pil/summary.json. Needs only qemu-system-arm (installed
# as root when missing) and the rustup target, not make test's whole set-up.
PIL_FIRMWARE := target/pil-firmware/$(EMBEDDED_TARGET)/release/pil-firmware
pil-setup:
	$(call require,$(QEMU_NEEDS))
	rustup target add $(EMBEDDED_TARGET)

pil: pil-setup venv
	cd crates/pil-firmware && cargo fmt --check && cargo clippy --locked --release -- -D warnings
	cd crates/pil-firmware && cargo test --locked --lib --target x86_64-unknown-linux-gnu
	cd crates/pil-firmware && cargo build --locked --release
	./build-fmu --platforms linux64 --out target/pil/fmu
	$(PY) -m quadfmu.interop.pil --firmware $(PIL_FIRMWARE) --fmu-dir target/pil/fmu --out target/pil

# The same, plus the laws' cost in f32 (BENCHMARKS.md): the firmware built against a copy of
# quadcore generated in target/pil/f32 with every f64 read as f32 (the shipped code is f64 and
# stays so). Not part of make test.
pil-f32: pil
	$(PY) -m quadfmu.interop.pil --firmware $(PIL_FIRMWARE) --fmu-dir target/pil/fmu --out target/pil --f32

lint:
	cargo fmt --all --check
	cargo clippy --workspace --all-targets --all-features -- -D warnings
	cargo clippy -p quadrotor-fmu --lib -- -D warnings  # the shipped binary's feature set
	cd crates/fmi-import-check && cargo fmt --check && \
	  cargo clippy --locked --target-dir ../../target/fmi-import-check -- -D warnings

rust-test:
	cargo test --workspace --all-features
	cargo test --all-features --benches  # each native benchmark once, tiny sizes (smoke)
	cargo build --release --features quadsim --bin quadsim

# On every core (pytest-xdist; PYTEST_WORKERS=0 runs them in this process), each test file on one
# worker, so that a module's fixtures are built once: 200 s instead of 420 s on 2 cores once
# everything is built. The 15 slowest tests are listed at the end.
PYTEST_WORKERS ?= auto
python-test: venv fmu bench-fmu mdbook
	$(PY) -m pytest -q -n $(PYTEST_WORKERS) --dist loadfile --durations=15 tests/python

# The FMU Compliance Checker's CS and ME runs (tests/python/test_compliance_checker.py) with a
# checker you built: make fmucheck FMUCHK=/path/to/fmuCheck.linux64. It is not on any package
# registry, so make test skips them.
fmucheck: venv fmu
	@test -n "$(FMUCHK)" || { echo "make fmucheck: set FMUCHK to a built fmuCheck.linux64"; exit 2; }
	FMUCHK="$(FMUCHK)" $(PY) -m pytest -q -rs tests/python/test_compliance_checker.py

# The docs book (README, "Where everything else is"): docs/book/src -> target/book/index.html,
# with the figures of docs/img copied beside it (docs/book/repo_links.py points the chapters'
# links at them). mdBook is pinned and, when $(MDBOOK) is not that version, installed there from
# crates.io with cargo, without its default features (serve, watch, search): 280 s of CPU
# (measured twice; wall time a few minutes on 2 idle cores), once per machine, since the versioned
# root under ~/.cargo outlives a clone and `make clean`. tests/python/test_book.py runs make docs.
MDBOOK_VERSION := 0.5.4
MDBOOK_ROOT    ?= $(HOME)/.cargo/mdbook-$(MDBOOK_VERSION)
MDBOOK         := $(MDBOOK_ROOT)/bin/mdbook
mdbook:
	@[ "$$($(MDBOOK) --version 2>/dev/null)" = "mdbook v$(MDBOOK_VERSION)" ] || \
	  cargo install mdbook --locked --version $(MDBOOK_VERSION) --no-default-features \
	    --root $(MDBOOK_ROOT)

docs: mdbook
	$(MDBOOK) build docs/book
	rm -rf target/book/img && cp -r docs/img target/book/img

# docs/RELIABILITY.md. The stable fuzzer over the exported C API (the crate fuzz/), every
# model of the library, from the committed seed corpus fuzz/corpus/.
fuzz-build:
	cargo build --release -p fuzz-fmi

# About a minute, fixed seed (part of make test).
fuzz-smoke: fuzz-build
	$(FUZZ_BIN) --seconds 60 --seed 1 --corpus fuzz/corpus

# The long run: make fuzz FUZZ_SECONDS=1200 FUZZ_SEED=7; inputs that reach new coverage are
# kept in target/fuzz/new-corpus (fold them in with fuzz-fmi --minimize).
fuzz: fuzz-build
	$(FUZZ_BIN) --seconds $(FUZZ_SECONDS) --seed $(FUZZ_SEED) --corpus fuzz/corpus \
	  --save-corpus target/fuzz/new-corpus

# 100 instances of each shipped FMU, full lifecycle with FMU state get/set/serialize, driven
# from C (tests/native/fmu_memcheck.c) on the shipped linux64 binary under valgrind memcheck, and
# the FMI 3.0 API in process: any invalid access or leak fails.
memcheck: fmu
	$(call require,$(VALGRIND_NEEDS))
	gcc -O1 -g -Wall -Wextra -Werror -o target/fmu_memcheck tests/native/fmu_memcheck.c -ldl -lm
	valgrind --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect,possible \
	  --errors-for-leak-kinds=definite,indirect,possible \
	  target/fmu_memcheck $(LINUX_SO) 100 200 modelDescription/QuadrotorController.xml \
	  modelDescription/QuadrotorPlant.xml modelDescription/QuadrotorScenario.xml \
	  modelDescription/QuadrotorSensor.xml
	# The FMI 3.0 API's in-process tests (crates/fmi23-export/tests/fmi3_api.rs) and the Model
	# Exchange ones of both APIs (tests/model_exchange.rs) under memcheck too, valgrind as cargo's
	# runner (the test harness's own thread leaves one "possibly lost" block). --all-features, as
	# rust-test builds them, so nothing is compiled twice.
	CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUNNER="valgrind --error-exitcode=99 --leak-check=full \
	  --errors-for-leak-kinds=definite,indirect" \
	  cargo test --workspace --all-features --test fmi3_api -- --test-threads=1
	CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUNNER="valgrind --error-exitcode=99 --leak-check=full \
	  --errors-for-leak-kinds=definite,indirect" \
	  cargo test --workspace --all-features --test model_exchange -- --test-threads=1

# The book's "The win64 binary" (docs/book/src/win64.md): the packaged win64 DLLs (controller,
# plant) driven by the C host tests/native/fmu_smoke.c under Wine, headless (prefix in
# target/wine/prefix), for all four laws, compared bit for bit with the same host on the linux64
# binaries; with a test-only bcryptprimitives.dll shim for Debian 12's Wine 8.0. wine-check: Wine and mingw-w64, by the
# same rule as make test's set-up (installed as root when missing, else make fails naming them).
wine-check:
	$(call require,$(WINE_NEEDS) $(MINGW_NEEDS))

wine-test: wine-check fmu
	tests/native/wine-compare.sh

# The book's "The aarch64 library" (docs/book/src/aarch64.md): the library built for aarch64 Linux, run under
# qemu-user by the C host built for aarch64, against the packaged linux64 binaries bit for bit
# (tests/native/aarch64-compare.sh). aarch64-check: the cross toolchain and qemu-user-static, by
# the same rule as make test's set-up; the rustup target.
aarch64-check:
	$(call require,$(AARCH64_NEEDS))
	rustup target add aarch64-unknown-linux-gnu

aarch64-test: aarch64-check fmu
	tests/native/aarch64-compare.sh

# BENCHMARKS.md: native (criterion, BENCH_ROUNDS rounds) and Python benchmarks (interleaved),
# instruction counts (callgrind), profiles, then bench/results/*.json, bench/results/summary.md
# and docs/img/bench_*.png. Every figure before and after in the same run: bench/baseline.sh
# builds BENCH_BASELINE (the commit before issue 18's arithmetic; BENCH_BASELINE=none for one
# column) beside the tree. Not part of `make test` (about 30 minutes); the smoke versions are
# (cargo test --benches, tests/python/test_bench.py).
BENCH_DIR    := target/bench
BENCH_ROUNDS ?= 3
BENCH_BASELINE ?= 88fb9d3
bench: setup fmu bench-fmu
	command -v perf >/dev/null || { apt-get update && DEBIAN_FRONTEND=noninteractive \
	  apt-get install -y linux-perf; } || echo "no perf: the native profile is skipped"
	cargo build --release --features quadsim --bin quadsim
	BENCH_BASELINE=$(BENCH_BASELINE) bench/baseline.sh
	BENCH_ROUNDS=$(BENCH_ROUNDS) bench/native.sh
	if [ -d $(BENCH_DIR)/baseline/bin ]; then \
	  $(PY) bench/pybench.py --fmu-dir $(BENCH_DIR)/baseline/fmu --out bench/results/python_before.json; \
	else rm -f bench/results/python_before.json; fi
	$(PY) bench/pybench.py
	$(PY) bench/profile_loop.py
	$(PY) bench/report.py --baseline $(BENCH_BASELINE)

# The floor of the Python benchmarks, target/bench/fmu/Passthrough.fmu: the crate
# crates/passthrough-fmu (our glue, a model that does no work), built and packaged as the shipped
# FMUs are (the binary without the packager's `tools`, in target/<triple>), linux64 only.
bench-fmu:
	cargo build --release -p passthrough-fmu --lib --target x86_64-unknown-linux-gnu
	cargo run --release -p passthrough-fmu --features tools --bin package-passthrough -- \
	  $(BENCH_DIR)/fmu target/x86_64-unknown-linux-gnu/release/libpassthrough_fmu.so

# Regenerate modelDescription/*.xml (FMI 2.0) and modelDescription/fmi3/*.xml (FMI 3.0) from the
# variable tables.
xml:
	cargo run --quiet --features tools --bin gen-xml

clean:
	cargo clean
	rm -rf $(VENV) results dist
