"""`make test` does all its own set-up on a fresh machine (issue 17).

Every external command make test runs — its recipes (``make -n -B test``), the shell scripts they
run, the commands the Python tests and the Rust code start, cargo's linkers — is either installed
by the set-up (the Makefile's ``SYSTEM_NEEDS``, the one list of Debian packages; the venv from
requirements.txt; mdBook, which the Makefile's ``mdbook`` target installs with cargo) or on the
bare machine image (``tests/bare-image-commands.txt``); ``.ci/run``
installs nothing and runs ``make test``; and the set-up's ``require`` rule installs only what is
missing, with one apt-get update, or fails naming the packages (apt-get and id faked on PATH).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
from shell_commands import commands  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
BARE = ROOT / "tests" / "bare-image-commands.txt"
# Commands cargo starts itself: rustc's linker for x86_64-unknown-linux-gnu, and the cc crate's
# compiler and archiver (crates/fmi23-export/build.rs); the cross linkers are in .cargo/config.toml.
CARGO_RUNS = {"cc", "ar"}


def _env(**extra: str) -> dict[str, str]:
    """The environment without the calling make's (make test runs this file)."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES", "DEBIAN_FRONTEND")}
    env.update(extra)
    return env


def _make(*args: str, **env: str) -> subprocess.CompletedProcess:
    return subprocess.run(["make", "--no-print-directory", *args], cwd=ROOT, env=_env(**env),
                          capture_output=True, text=True, timeout=120)


def _system_needs() -> dict[str, str]:
    r = _make("-s", "--eval", "print-needs: ; @echo $(SYSTEM_NEEDS)", "print-needs")
    assert r.returncode == 0, r.stderr
    return dict(need.split("=", 1) for need in r.stdout.split())


def _cargo_installed() -> set[str]:
    """The tools make test installs itself with cargo install (the Makefile's mdbook target)."""
    r = _make("-s", "--eval", "print-tools: ; @echo $(MDBOOK)", "print-tools")
    assert r.returncode == 0, r.stderr
    return set(r.stdout.split())


def _bare_image() -> dict[str, str]:
    rows = [line.split() for line in BARE.read_text().splitlines()
            if line.strip() and not line.startswith("#")]
    assert all(len(row) == 2 for row in rows), "each line: COMMAND SOURCE"
    return dict(rows)


def _script_commands(path: Path, seen: set[Path]) -> set[str]:
    """The commands of a shell script of the repo and of the repo's scripts it runs."""
    if path in seen or not path.is_file():
        return set()
    seen.add(path)
    with path.open("rb") as f:
        first = f.readline().decode(errors="replace").strip()
    if not (first.startswith("#!") and re.search(r"\b(ba)?sh\b", first)):
        return set()  # a binary (target/…, .venv/bin/python) or another language
    text = path.read_text()
    # A repo file it sources (`. tests/native/compare-lib.sh`) is read as part of it: its
    # functions are the script's, its commands the script's.
    for lib in re.findall(r"^\s*(?:\.|source)\s+([\w./-]+)\s*$", text, re.M):
        if not lib.startswith("/") and (ROOT / lib).is_file():
            text = (ROOT / lib).read_text() + "\n" + text
    found = set(first[2:].split()[:2]) - {"-e"}  # the interpreter: /usr/bin/env bash
    found |= commands(text)[0]
    for cmd in list(found):
        if "/" in cmd and not cmd.startswith("/"):
            found |= _script_commands(ROOT / cmd, seen)
    return {Path(c).name if c.startswith("/usr/bin/") else c for c in found}


def _python_files() -> list[Path]:
    """The Python that make test runs: the tests, the package, the bench scripts they run."""
    files = sorted((ROOT / "tests" / "python").glob("*.py"))
    bench = {m for f in files for m in re.findall(r'"bench"\s*/\s*"(\w+\.py)"', f.read_text())}
    return files + sorted((ROOT / "python").rglob("*.py")) + [ROOT / "bench" / b for b in bench]


def _python_commands() -> tuple[set[str], set[str]]:
    """(commands started by name or looked up on PATH, commands taken from the venv's bin/)."""
    by_name, venv = set(), set()
    for f in _python_files():
        text = f.read_text()
        by_name |= set(re.findall(r'\b(?:run|call|check_call|check_output|Popen)\(\s*\[\s*"([^"]+)"',
                                  text))
        by_name |= set(re.findall(r'shutil\.which\(\s*"([^"]+)"', text))
        venv |= set(re.findall(r'with_name\(\s*"([^"]+)"', text))
    return by_name, venv


def _rust_commands() -> set[str]:
    found = set()
    for top in ("src", "crates", "tests", "bench"):
        for f in (ROOT / top).rglob("*.rs"):
            found |= set(re.findall(r'Command::new\(\s*"([^"]+)"', f.read_text()))
    return found


def _cargo_linkers() -> set[str]:
    return set(re.findall(r'^\s*linker\s*=\s*"([^"]+)"',
                          (ROOT / ".cargo" / "config.toml").read_text(), re.M))


def _make_test_recipes() -> str:
    r = _make("-n", "-B", "test")
    assert r.returncode == 0, r.stderr
    return r.stdout


def make_test_commands() -> tuple[set[str], set[str]]:
    """(every command make test runs that the machine must provide, those from the venv)."""
    found = commands(_make_test_recipes())[0]
    seen: set[Path] = set()
    for cmd in list(found):
        if "/" in cmd and not cmd.startswith("/"):
            found |= _script_commands(ROOT / cmd, seen)
    by_name, venv = _python_commands()
    found |= by_name | _rust_commands()
    if "cargo" in found:
        found |= CARGO_RUNS | _cargo_linkers()
    return found, venv


def test_every_command_make_test_runs_is_set_up_or_on_the_bare_image():
    needs, bare, tools = _system_needs(), _bare_image(), _cargo_installed()
    found, venv = make_test_commands()
    # The reading itself: it sees the commands inside the scripts and behind cargo.
    assert {"wine", "wineboot", "x86_64-w64-mingw32-nm", "valgrind", "cc",
            "x86_64-w64-mingw32-gcc", "fmutool"} | tools <= found
    unaccounted, not_in_repo = [], []
    for cmd in sorted(found):
        if cmd in needs or cmd in bare or cmd in venv or cmd in tools or cmd.startswith(".venv/bin/"):
            continue
        if "/" in cmd and not cmd.startswith("/"):  # the repo's scripts, what make test builds
            if not (cmd.startswith("target/") or (ROOT / cmd).exists()):
                not_in_repo.append(cmd)
            continue
        unaccounted.append(cmd)
    assert not unaccounted, (
        f"make test runs {unaccounted}, which neither its set-up installs (Makefile, "
        f"SYSTEM_NEEDS) nor the bare image has ({BARE.relative_to(ROOT)})")
    assert not not_in_repo, f"make test runs {not_in_repo}: not in the repo, not under target/"
    # No stale entry: each command of SYSTEM_NEEDS is run (wine64, behind wine, has none on PATH).
    stale = [c for c in needs if c not in found and not c.startswith("/")]
    assert not stale, f"SYSTEM_NEEDS lists {stale}, which make test does not run"


def test_bare_image_commands_are_here_and_from_the_packages_named():
    """Each listed command is on this machine (CI's is a bare image plus make test's set-up);
    a Debian one belongs to the package the list names (following alternatives' links)."""
    bare = _bare_image()
    missing = [c for c in bare if shutil.which(c) is None]
    assert not missing, f"{BARE.relative_to(ROOT)} lists {missing}, which this machine lacks"
    if shutil.which("dpkg-query") is None:
        pytest.skip("not a Debian machine: the packages cannot be checked")
    chains: dict[str, list[str]] = {}
    for cmd, source in bare.items():
        if source in ("rustup", "pyenv"):
            continue
        chain: list[str] = []
        # Every one on PATH: the image may have a second copy under /usr/local (its git).
        for path in {os.path.join(d, cmd) for d in os.get_exec_path()
                     if os.access(os.path.join(d, cmd), os.X_OK)}:
            hops = 0
            while path and hops < 4:
                chain += [path, path.replace("/usr/bin/", "/bin/", 1)]  # merged /usr: dpkg's path
                target = os.readlink(path) if os.path.islink(path) else None
                path = os.path.join(os.path.dirname(path), target) if target else None
                hops += 1
        chains[cmd] = chain
    listed = sorted({p for chain in chains.values() for p in chain})
    out = subprocess.run(["dpkg-query", "-S", *listed], capture_output=True, text=True).stdout
    owners: dict[str, set[str]] = {}
    for line in out.splitlines():
        pkgs, _, path = line.partition(": ")
        owners.setdefault(path.strip(), set()).update(
            p.strip().split(":")[0] for p in pkgs.split(","))
    wrong = {cmd: sorted(set().union(*(owners.get(p, set()) for p in chain)))
             for cmd, chain in chains.items()
             if bare[cmd] not in set().union(*(owners.get(p, set()) for p in chain))}
    assert not wrong, f"these commands come from other packages than listed: {wrong}"


def test_ci_run_only_runs_make_test():
    text = (ROOT / ".ci" / "run").read_text()
    found, _ = commands(text)
    assert found - {"dirname"} == {"make"}, f".ci/run runs {sorted(found)}: its set-up is make's"
    code = [line for line in text.splitlines() if line.strip() and not line.startswith("#")]
    assert code[-1].strip() == "make test", "the README's test command, last"
    assert "set -euo pipefail" in code and "export DEBIAN_FRONTEND=noninteractive" in code
    assert not re.search(r"apt-get|rustup|pip\b", "\n".join(code))


def test_the_set_up_comes_first_and_adds_the_rust_targets_it_builds_for():
    lines = [line for line in _make_test_recipes().splitlines() if not line.startswith(" ")]
    first_build = next(i for i, line in enumerate(lines)
                       if line.startswith(("cargo", "./build-fmu", "gcc")))
    install = next(i for i, line in enumerate(lines) if "apt-get" in line)
    rustup = next(i for i, line in enumerate(lines) if line.startswith("rustup target add"))
    assert install < first_build and rustup < first_build
    added = set(lines[rustup].split()[3:])
    built = set(re.findall(r"--target\s+(\S+)", "\n".join(lines)))
    built |= set(re.findall(r"^\[target\.([\w-]+)\]", (ROOT / ".cargo/config.toml").read_text(),
                            re.M))
    host = {"x86_64-unknown-linux-gnu"}
    assert built - host <= added, f"built for {sorted(built - host - added)}, never added"


# ------------------------------------------------------------ the require rule, apt-get faked
FAKE_APT = """#!/bin/sh
echo "${DEBIAN_FRONTEND:-unset} $*" >> "$APT_LOG"
case " $* " in *" install "*)
  for a; do case "$a" in fakepkg-[a-z]) for c in "fakecmd-${a#fakepkg-}" "fakecmd-${a#fakepkg-}2"
    do printf '#!/bin/sh\\n' > "$FAKE_BIN/$c"; chmod +x "$FAKE_BIN/$c"; done;; esac; done;;
esac
"""


@pytest.fixture
def fake(tmp_path):
    """PATH with a fake apt-get (logs its calls; installing fakepkg-X brings the commands
    fakecmd-X and fakecmd-X2) and a fake `id -u`."""
    bin_ = tmp_path / "bin"
    bin_.mkdir()
    (bin_ / "apt-get").write_text(FAKE_APT)
    log = tmp_path / "apt.log"
    log.touch()

    def run(needs: str, uid: int = 0, target: str = "system") -> tuple[subprocess.CompletedProcess,
                                                                       list[str]]:
        (bin_ / "id").write_text(f'#!/bin/sh\n[ "$1" = -u ] && echo {uid} && exit 0\n'
                                 f'exec /usr/bin/id "$@"\n')
        for f in bin_.iterdir():
            f.chmod(0o755)
        r = _make(target, f"SYSTEM_NEEDS={needs}", f"WINE_NEEDS={needs}", "MINGW_NEEDS=",
                  PATH=f"{bin_}:{os.environ['PATH']}", APT_LOG=str(log), FAKE_BIN=str(bin_))
        return r, log.read_text().splitlines()
    return run


def test_require_installs_only_the_missing_packages_with_one_update(fake):
    needs = "fakecmd-a=fakepkg-a fakecmd-b=fakepkg-b fakecmd-a2=fakepkg-a sh=dash"
    r, calls = fake(needs)
    assert r.returncode == 0, r.stderr
    assert [c.split(" -o ")[0] for c in calls] == ["unset", "noninteractive"], calls
    assert calls[0].endswith(" update -q")
    assert calls[1].endswith(" install -y -q --no-install-recommends fakepkg-a fakepkg-b"), calls
    assert "installing fakepkg-a fakepkg-b (for fakecmd-a fakecmd-b fakecmd-a2;" in r.stdout
    # Everything there now: harmless, no apt-get at all; the same for wine-check's subset.
    for target in ("system", "wine-check"):
        r, again = fake(needs, target=target)
        assert r.returncode == 0 and again == calls, (target, r.stderr, again)


def test_require_without_root_fails_naming_the_packages(fake):
    r, calls = fake("fakecmd-a=fakepkg-a sh=dash fakecmd-b=fakepkg-b", uid=1000)
    assert r.returncode != 0 and calls == []
    assert "missing: fakecmd-a fakecmd-b, which make test needs" in r.stderr
    assert "apt-get install --no-install-recommends fakepkg-a fakepkg-b" in r.stderr


def test_require_fails_when_the_package_does_not_bring_the_command(fake):
    r, calls = fake("fakecmd-a=fakepkg-a fakecmd-z=fakepkg-none")
    assert r.returncode != 0 and len(calls) == 2
    assert "still missing after apt-get install fakepkg-a fakepkg-none: fakecmd-z\n" in r.stderr


def test_require_takes_an_absolute_path_as_a_file_that_must_exist(fake, tmp_path):
    """A package that brings no command (libc6-dev-arm64-cross) is named by a file of it."""
    present = tmp_path / "crt1.o"
    present.write_text("")  # not executable: a file, not a command
    r, calls = fake(f"{present}=fakepkg-p sh=dash")
    assert r.returncode == 0 and calls == [], (r.stderr, calls)
    r, calls = fake(f"{tmp_path}/absent.o=fakepkg-n sh=dash")
    assert r.returncode != 0 and calls[1].endswith(" --no-install-recommends fakepkg-n"), calls
    assert f"still missing after apt-get install fakepkg-n: {tmp_path}/absent.o" in r.stderr


def test_the_real_set_up_is_harmless_when_everything_is_there(fake):
    needs = _system_needs()
    if any(not Path(c).exists() if c.startswith("/") else shutil.which(c) is None for c in needs):
        pytest.skip("some of SYSTEM_NEEDS is missing here: make system installs it")
    r, calls = fake(" ".join(f"{c}={p}" for c, p in needs.items()))
    assert r.returncode == 0 and calls == [], (r.stderr, calls)


# ------------------------------------------------------------ the reading of shell text
def test_shell_reading_sees_through_arrays_substitutions_and_cases():
    text = """LIMIT=(timeout 300)
MODELS=(QuadrotorController QuadrotorPlant)
need() { command -v "$1" >/dev/null || fail "$1"; }
case "$x" in all|auto) ;; linux64) echo "$(uname -m)" ;; esac
"${LIMIT[@]}" wineboot -i >/dev/null 2>&1 || true  # a comment: notacommand
n=$((n + 1)); echo "ok $((rows * 16)) $(dpkg-query -W wine 2>/dev/null || echo '?')"
python3 - <<'EOF'
import this_is_python
EOF
for m in "${MODELS[@]}"; do grep -c x "$m" | sort; done
"""
    found, functions = commands(text)
    assert found == {"timeout", "wineboot", "uname", "dpkg-query", "python3", "grep", "sort",
                     "fail"}
    assert functions == {"need"}
