"""The README's "Use it" section (issue 14): both of its python blocks run exactly as written, in
a fresh folder holding the three FMUs (the README tells the user to build them there), each in a
child process with matplotlib's Agg backend; what the README says they print is what they print."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

README = Path(__file__).resolve().parents[2] / "README.md"
TIMEOUT = 600


def use_it_section() -> str:
    text = README.read_text(encoding="utf-8")
    start = text.index("\n## Use it\n")
    end = text.index("\n## ", start + 1)
    return text[start:end]


def python_blocks() -> list[str]:
    return re.findall(r"^```python\n(.*?)^```$", use_it_section(), flags=re.S | re.M)


def claimed_output(block_index: int) -> str:
    """The line the README says block `block_index` prints: `It prints `...`` after the block."""
    after = use_it_section().split("```python")[block_index + 1].split("```", 1)[1]
    m = re.search(r"It prints `([^`]*)`", after)
    assert m, f"the README says nothing about what block {block_index + 1} prints"
    return m.group(1)


def run_block(code: str, fmu_dir: Path, workdir: Path) -> subprocess.CompletedProcess:
    for model in ("RPDrive", "FlexibleArm", "RPSystem"):
        shutil.copy(fmu_dir / f"{model}.fmu", workdir / f"{model}.fmu")
    script = workdir / "snippet.py"
    script.write_text(code, encoding="utf-8")
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(workdir / "mplconfig"))
    r = subprocess.run([sys.executable, script.name], cwd=workdir, env=env, capture_output=True,
                       text=True, timeout=TIMEOUT, stdin=subprocess.DEVNULL)
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout}\n{r.stderr[-4000:]}"
    return r


def test_the_section_has_the_fmpy_snippet_and_the_worked_example():
    blocks = python_blocks()
    assert len(blocks) == 2, blocks
    assert "RPSystem.fmu" in blocks[0] and "plt.savefig" in blocks[0]
    assert "RPDrive.fmu" in blocks[1] and "FlexibleArm.fmu" in blocks[1]


def test_fmpy_snippet_runs_as_written_and_plots_the_tip(fmu_dir, tmp_path):
    r = run_block(python_blocks()[0], fmu_dir, tmp_path)
    png = tmp_path / "tip.png"
    assert png.is_file(), r.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert png.stat().st_size > 10_000, "an empty figure"
    assert claimed_output(0) in r.stdout.splitlines(), r.stdout


def test_libcosim_example_runs_as_written_and_matches_rpsystem(fmu_dir, tmp_path):
    r = run_block(python_blocks()[1], fmu_dir, tmp_path)
    line = claimed_output(1)
    assert line in r.stdout.splitlines(), r.stdout
    coupled = float(re.search(r"([0-9.]+) mm", line).group(1)) * 1e-3
    system = simulate_fmu(str(fmu_dir / "RPSystem.fmu"), stop_time=1.0, step_size=1e-4,
                          start_values={"supply.f": 30.0}, output=["arm.w_tip"])
    peak = float(np.max(np.abs(system["arm.w_tip"])))
    assert coupled == pytest.approx(peak, rel=1e-3), (coupled, peak)
