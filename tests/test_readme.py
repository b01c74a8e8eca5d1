"""The README's commands are the ones CI runs (a newcomer types what CI checks)."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _ci_test_command() -> str:
    lines = (ROOT / ".ci" / "run").read_text().splitlines()
    marker = next(i for i, line in enumerate(lines) if line.startswith("# --- the README"))
    return lines[marker + 1].strip()


def test_ci_runs_the_readme_test_command():
    command = _ci_test_command()
    assert "cargo test" in command and "pytest" in command
    assert command in (ROOT / "README.md").read_text()


def test_readme_opens_with_the_install_and_main_job_command():
    text = (ROOT / "README.md").read_text()
    first_block = text.split("```bash", 1)[1].split("```", 1)[0]
    assert "pip install ." in first_block and "robowalk compare" in first_block
