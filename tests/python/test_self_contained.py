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
