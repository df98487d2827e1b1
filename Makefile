# Quadrotor CGNFTSMC FMUs. Two entry points (README quick start):
#   make paper   set up, build the FMUs, run the paper's four-controller comparison
#   make test    set up, build the FMUs, run every test
# Set-up is idempotent: rustup targets, Debian's mingw-w64 (for the win64 binary, via apt-get
# when missing), a Python venv in .venv with the pinned requirements.

VENV    := .venv
PY      := $(VENV)/bin/python
EMBEDDED_TARGET := thumbv7em-none-eabihf
FMUS    := target/fmu/QuadrotorController.fmu target/fmu/QuadrotorPlant.fmu target/fmu/QuadrotorScenario.fmu

.PHONY: paper test setup toolchain venv fmu embedded lint rust-test python-test xml clean

paper: setup fmu
	$(PY) -m quadfmu paper

test: setup lint rust-test embedded fmu python-test

setup: toolchain venv

toolchain:
	rustup target add $(EMBEDDED_TARGET) x86_64-pc-windows-gnu
	command -v x86_64-w64-mingw32-gcc >/dev/null || \
	  { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y gcc-mingw-w64-x86-64; }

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
	cargo build --release --bin quadsim

python-test: venv fmu
	$(PY) -m pytest -q tests/python

# Regenerate modelDescription/*.xml from the variable tables.
xml:
	cargo run --quiet --features tools --bin gen-xml

clean:
	cargo clean
	rm -rf $(VENV) results
