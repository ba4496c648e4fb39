"""The README and the user guide (docs/*.md) as a user reads them: every command and code block
they show runs as written, what they say a block prints is what it prints, every link between
them resolves, and the README stays short.

Blocks are fenced with a language: `sh` (commands, run with bash in order, `set -e`), `python`
(run with the test environment's interpreter) or `text` (output and synopses, not run). The
blocks of one document run in order in one fresh folder holding the FMUs (as the README tells a
user to build them there, and `target/fmus` pointing at the built ones), with `fmu-build` on the
path; `cargo run --release -p fmu-build -- ` is that binary. A block that must not run here (the
main job, the benchmark, the suite itself) carries an HTML comment `<!-- doc-test: check-only:
why -->` on the line above it; of such a block the test checks what can be checked without
running it: a subcommand's `--help`, a script's syntax, that a named test exists."""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
GUIDE = sorted((ROOT / "docs").glob("*.md"))
DOCUMENTS = [README, *GUIDE]
LINKED = [*DOCUMENTS, ROOT / "CHANGELOG.md", *sorted((ROOT / "docs" / "reference").glob("*.md"))]
MAX_README_LINES = 250
TIMEOUT = 900
FENCE = re.compile(r"^```([^\n`]*)\n(.*?)^```$", re.S | re.M)
CARGO_RUN = "cargo run --release -p fmu-build -- "


@dataclass
class Block:
    path: Path
    line: int
    language: str
    code: str
    check_only: str | None  # the reason, for a block that is not run
    claimed: str | None  # what the text after it says it prints

    def __str__(self) -> str:
        return f"{self.path.relative_to(ROOT)}:{self.line} ({self.language})"


def blocks(path: Path) -> list[Block]:
    text = path.read_text(encoding="utf-8")
    out = []
    for m in FENCE.finditer(text):
        before = text[: m.start()].rstrip("\n").rsplit("\n", 1)[-1]
        mark = re.fullmatch(r"<!-- doc-test: check-only: (.+) -->", before.strip())
        after = text[m.end():].split("\n\n", 2)
        paragraph = after[1] if len(after) > 1 else ""
        claim = re.match(r"\s*It prints `([^`]*)`", paragraph)
        out.append(Block(path, text[: m.start()].count("\n") + 1, m.group(1).strip(), m.group(2),
                         mark.group(1) if mark else None, claim.group(1) if claim else None))
    return out


def commands(code: str) -> list[str]:
    """The command lines of an sh block, continuation lines joined."""
    return [c.strip() for c in code.replace("\\\n", " ").splitlines() if c.strip() and not c.strip().startswith("#")]


def fmu_build_binary() -> Path:
    """The binary RP_FMU_BUILD names (tests/run_all.sh sets it), else the release build's."""
    exe = Path(os.environ.get("RP_FMU_BUILD") or ROOT / "target" / "release" / "fmu-build")
    if not exe.is_file():
        pytest.fail(f"{exe} is missing: build it with cargo build --release -p fmu-build", pytrace=False)
    return exe


def workdir(fmu_dir: Path, tmp: Path) -> tuple[Path, dict[str, str]]:
    """A fresh folder as a user's, and the environment the blocks run in."""
    for model in ("RPDrive", "FlexibleArm", "RPSystem", "RPRobot", "RPAxes", "RPController"):
        shutil.copy(fmu_dir / f"{model}.fmu", tmp / f"{model}.fmu")
    shutil.copytree(fmu_dir / "fmi3", tmp / "fmi3")
    (tmp / "target").mkdir()
    (tmp / "target" / "fmus").symlink_to(fmu_dir)
    (tmp / "results").mkdir()
    bin_dir = tmp / ".bin"
    bin_dir.mkdir()
    (bin_dir / "fmu-build").symlink_to(fmu_build_binary())
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp / ".mplconfig"),
               # The test environment's bin first: its python is the one with the tools.
               PATH=f"{Path(sys.executable).parent}{os.pathsep}{bin_dir}{os.pathsep}{os.environ['PATH']}")
    return tmp, env


def run(block: Block, cwd: Path, env: dict[str, str]) -> str:
    if block.language == "python":
        script = cwd / f".block_{block.line}.py"
        script.write_text(block.code, encoding="utf-8")
        argv = [sys.executable, script.name]
    else:
        argv = ["bash", "-e", "-o", "pipefail", "-c", block.code.replace(CARGO_RUN, "fmu-build ")]
    r = subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True, timeout=TIMEOUT,
                       stdin=subprocess.DEVNULL)
    assert r.returncode == 0, f"{block}: exit {r.returncode}\n{r.stdout[-3000:]}\n{r.stderr[-4000:]}"
    if block.claimed is not None:
        assert block.claimed in r.stdout.splitlines(), f"{block}: does not print {block.claimed!r}:\n{r.stdout}"
    return r.stdout


def check(block: Block, env: dict[str, str], cwd: Path) -> None:
    """What can be checked of a block that is not run."""
    assert block.language == "sh", f"{block}: only sh blocks are marked check-only"
    for command in commands(block.code):
        words = shlex.split(command.replace(CARGO_RUN, "fmu-build "))
        if words[0] == "fmu-build":
            argv = ["fmu-build", words[1], "--help"]
        elif words[:3] == ["python", "-m", "rpstudy"]:
            argv = ["python", "-m", "rpstudy", words[3], "--help"]
        elif words[0] == "bash":
            argv = ["bash", "-n", str(ROOT / words[1])]
        elif words[:2] == ["cargo", "test"]:
            name = words[words.index("--test") + 1]
            assert list(ROOT.glob(f"**/tests/{name}.rs")), f"{block}: no test {name}"
            continue
        elif "pytest" in words:
            assert all((ROOT / w).exists() for w in words if w.startswith("tests/")), f"{block}: {command}"
            continue
        else:
            pytest.fail(f"{block}: no way to check {command!r}")
        r = subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True, timeout=120,
                           stdin=subprocess.DEVNULL)
        assert r.returncode == 0, f"{block}: {' '.join(argv)}: exit {r.returncode}\n{r.stderr[-2000:]}"


def test_the_readme_is_short():
    lines = README.read_text(encoding="utf-8").count("\n")
    assert lines <= MAX_README_LINES, f"README.md has {lines} lines (at most {MAX_README_LINES})"


def test_the_readme_keeps_the_two_commands():
    text = README.read_text(encoding="utf-8")
    assert "`cargo run --release -p fmu-build -- experiments --out results`" in text
    assert "`bash tests/run_all.sh`" in text
    assert "exec bash tests/run_all.sh" in (ROOT / ".ci" / "run").read_text(encoding="utf-8")


def test_every_block_has_a_language_and_check_only_is_rare():
    found = [b for d in DOCUMENTS for b in blocks(d)]
    assert len(found) >= 20, len(found)
    for b in found:
        assert b.language in ("sh", "python", "text"), f"{b}: fence with language {b.language!r}"
    marked = [b for b in found if b.check_only]
    runnable = [b for b in found if b.language != "text"]
    assert len(marked) <= len(runnable) // 4, [str(b) for b in marked]


def slug(heading: str) -> str:
    """A heading's anchor as GitHub makes it."""
    s = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return s.replace(" ", "-")


def test_every_link_between_the_documents_resolves():
    for doc in LINKED:
        text = FENCE.sub("", doc.read_text(encoding="utf-8"))
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+:", target):
                continue  # a web address: not followed (the documents need none to be read)
            path, _, fragment = target.partition("#")
            file = (doc.parent / path).resolve() if path else doc
            assert file.exists(), f"{doc.relative_to(ROOT)}: broken link {target}"
            if fragment and file.suffix == ".md":
                headings = re.findall(r"^#+ (.+)$", file.read_text(encoding="utf-8"), re.M)
                assert fragment in {slug(h) for h in headings}, f"{doc.relative_to(ROOT)}: no #{fragment} in {path}"


@pytest.mark.parametrize("doc", DOCUMENTS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_command_and_code_block_runs_as_written(doc, fmu_dir, tmp_path):
    cwd, env = workdir(fmu_dir, tmp_path)
    ran = 0
    for block in blocks(doc):
        if block.language == "text":
            continue
        if block.check_only:
            check(block, env, cwd)
        else:
            run(block, cwd, env)
            ran += 1
    print(f"{doc.relative_to(ROOT)}: {ran} blocks run")


def readme_block(index: int) -> Block:
    return [b for b in blocks(README) if b.language == "python"][index]


def test_the_fmpy_snippet_plots_the_tip(fmu_dir, tmp_path):
    cwd, env = workdir(fmu_dir, tmp_path)
    block = readme_block(0)
    assert "RPSystem.fmu" in block.code and "plt.savefig" in block.code
    run(block, cwd, env)
    png = cwd / "tip.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert png.stat().st_size > 10_000, "an empty figure"


def test_the_libcosim_example_matches_rpsystem(fmu_dir, tmp_path):
    cwd, env = workdir(fmu_dir, tmp_path)
    block = readme_block(1)
    assert "RPDrive.fmu" in block.code and "FlexibleArm.fmu" in block.code
    run(block, cwd, env)
    coupled = float(re.search(r"([0-9.]+) mm", block.claimed).group(1)) * 1e-3
    system = simulate_fmu(str(fmu_dir / "RPSystem.fmu"), stop_time=1.0, step_size=1e-4,
                          start_values={"supply.f": 30.0}, output=["arm.w_tip"])
    peak = float(np.max(np.abs(system["arm.w_tip"])))
    assert coupled == pytest.approx(peak, rel=1e-3), (coupled, peak)
