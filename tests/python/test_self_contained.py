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
