"""The repository stands on its own: licence files, one project version, a changelog."""

import re
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _workspace() -> dict:
    return tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["package"]


def test_licence_files_exist_and_readme_names_them():
    assert _workspace()["license"] == "MIT OR Apache-2.0"
    mit = (ROOT / "LICENSE-MIT").read_text()
    apache = (ROOT / "LICENSE-APACHE").read_text()
    assert mit.startswith("MIT License") and "Permission is hereby granted, free of charge" in mit
    assert "Copyright (c)" in mit and _workspace()["authors"][0] in mit
    assert "Apache License" in apache and "Version 2.0, January 2004" in apache
    assert "END OF TERMS AND CONDITIONS" in apache
    readme = (ROOT / "README.md").read_text()
    licence = readme.split("## Licence", 1)[1]
    for name in ("LICENSE-MIT", "LICENSE-APACHE"):
        assert f"]({name})" in licence, f"README's licence section does not link {name}"


def test_changelog_has_unreleased_and_the_current_version():
    text = (ROOT / "CHANGELOG.md").read_text()
    assert "Keep a Changelog" in text
    headings = re.findall(r"^## (.+)$", text, re.M)
    assert headings[0] == "[Unreleased]"
    assert any(re.fullmatch(rf"\[{re.escape(_workspace()['version'])}\] - \d{{4}}-\d{{2}}-\d{{2}}", h)
               for h in headings), headings


# Spelled in pieces so that this file does not match itself.
_FORBIDDEN = re.compile("|".join([
    r"\b" + "SP" + r'EC\b(?!")',           # the project's spec, outside the repository
    "shared" + "/seed",                    # the paper's copy, outside the repository
    "seed" + " paper",
]))
_DESIGN_REF = re.compile(r"[Dd]esign(?:\.md)? §(\d+)((?:–§\d+)?)")


def _tracked_texts():
    import subprocess

    r = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], capture_output=True)
    if r.returncode != 0:
        import pytest

        pytest.skip("not a git checkout")
    for name in r.stdout.decode().split("\0"):
        path = ROOT / name
        if not name or not path.is_file():
            continue
        try:
            yield name, path.read_text()
        except UnicodeDecodeError:
            continue  # binary


def _design_sections() -> set[int]:
    text = (ROOT / "docs" / "design.md").read_text()
    return {int(n) for n in re.findall(r"^## (\d+)\. ", text, re.M)}


def test_no_reference_to_documents_outside_the_repository():
    hits = [f"{name}:{i}: {line.strip()[:100]}"
            for name, text in _tracked_texts()
            for i, line in enumerate(text.splitlines(), 1) if _FORBIDDEN.search(line)]
    assert not hits, "cite docs/design.md (design §N) instead:\n" + "\n".join(hits)


def test_design_sections_are_numbered_and_every_reference_exists():
    sections = _design_sections()
    assert sections == set(range(1, 11)), sections
    refs = []
    for name, text in _tracked_texts():
        for m in _DESIGN_REF.finditer(text):
            numbers = [int(m.group(1))] + [int(n) for n in re.findall(r"\d+", m.group(2))]
            refs += [(name, n) for n in numbers]
    assert len(refs) > 50, "the references' pattern no longer matches"
    missing = [(name, n) for name, n in refs if n not in sections]
    assert not missing, f"references to sections docs/design.md does not have: {missing}"
    # Inside the design document, every "§N" is one of its sections.
    own = {int(n) for n in re.findall(r"§(\d+)", (ROOT / "docs" / "design.md").read_text())}
    assert own <= sections, own - sections
