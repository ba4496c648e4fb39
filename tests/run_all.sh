#!/usr/bin/env bash
# The project's test suite: formatting, lints, the FMU build, the Rust tests, the memory
# checks (valgrind, AddressSanitizer), a short fuzz stage and the external-tool acceptance
# tests (FMPy, FMU Manipulation Toolbox, a C importer, the masters, and headless Chromium on
# the FMUs' documentation pages).
#
#   bash tests/run_all.sh
#
# Needs Rust (cargo with rustfmt and clippy), Python 3.11 with pip, and gcc. The build stage
# installs the portable linker (ziglang from PyPI, cargo-zigbuild from crates.io) into
# target/tools on first use (fmu-build/src/packaging/portable.rs), the fuzz stage cargo-fuzz
# (tests/fuzz.sh). The Python tools are
# installed into .venv at the repository root, from tests/requirements.txt; .venv is reused while
# the stamp file in it holds the sha256 of tests/requirements.txt, and rebuilt from nothing
# otherwise. Set PYTHON to choose the interpreter that creates it (default: python3).
# Every stage must pass; the script exits non-zero at the first one that does not, and prints
# the wall time of each stage and of the whole suite.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$PWD

PYTHON=${PYTHON:-python3}
VENV=$ROOT/.venv
REQUIREMENTS=$ROOT/tests/requirements.txt
STAMP=$VENV/.requirements.sha256
FMU_DIR=$ROOT/target/fmus

SUITE_START=$EPOCHREALTIME
STAGE_NAMES=()
STAGE_TIMES=()
CURRENT_STAGE=""
CURRENT_START=""

elapsed() { # elapsed START -> seconds since START, 1 decimal
    awk -v a="$1" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }'
}

stage_begin() {
    CURRENT_STAGE=$1
    CURRENT_START=$EPOCHREALTIME
    printf '\n==> stage %s\n' "$CURRENT_STAGE"
}

stage_end() {
    local t
    t=$(elapsed "$CURRENT_START")
    STAGE_NAMES+=("$CURRENT_STAGE")
    STAGE_TIMES+=("$t")
    printf '==> stage %s: passed in %s s\n' "$CURRENT_STAGE" "$t"
    CURRENT_STAGE=""
}

summary() {
    local rc=$?
    local i
    echo
    echo "==> timings"
    for i in "${!STAGE_NAMES[@]}"; do
        printf '    %-10s %8s s  passed\n' "${STAGE_NAMES[$i]}" "${STAGE_TIMES[$i]}"
    done
    if [[ -n $CURRENT_STAGE ]]; then
        printf '    %-10s %8s s  FAILED (exit %d)\n' "$CURRENT_STAGE" "$(elapsed "$CURRENT_START")" "$rc"
    fi
    printf '    %-10s %8s s\n' "total" "$(elapsed "$SUITE_START")"
    if [[ $rc -eq 0 ]]; then
        echo "==> all stages passed"
    else
        echo "==> FAILED${CURRENT_STAGE:+ in stage $CURRENT_STAGE} (exit $rc)"
    fi
}
trap summary EXIT

requirements_hash() {
    sha256sum "$REQUIREMENTS" | cut -d' ' -f1
}

# Creates .venv from nothing and installs the pinned requirements into it.
build_venv() {
    rm -rf "$VENV"
    if ! "$PYTHON" -m venv "$VENV"; then
        # Debian's python3 without python3-venv has no ensurepip: make the environment without
        # pip and install into it with the interpreter's own pip.
        echo "note: '$PYTHON -m venv' failed; retrying without pip in the environment"
        rm -rf "$VENV"
        "$PYTHON" -m venv --without-pip "$VENV"
        "$PYTHON" -m pip --python "$VENV/bin/python" install --no-input --disable-pip-version-check \
            -r "$REQUIREMENTS"
    else
        "$VENV/bin/python" -m pip install --no-input --disable-pip-version-check -r "$REQUIREMENTS"
    fi
    requirements_hash >"$STAMP"
}

# ecos (ecospy) links against Debian's libtbb12. Install it when it is missing: CI runs as
# root on Debian 12; elsewhere a missing package makes this stage fail with apt's message.
stage_begin libtbb
if dpkg-query -W -f='${Status}' libtbb12 2>/dev/null | grep -q 'install ok installed'; then
    echo "libtbb12 is installed"
else
    echo "installing libtbb12 (needed by ecospy)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libtbb12 >/dev/null
fi
stage_end

# The FMUs' documentation pages are tested in a real browser (tests/python/test_docs_browser.py):
# Debian's chromium, installed when it is missing, like libtbb12.
stage_begin chromium
if command -v chromium >/dev/null 2>&1; then
    echo "chromium is installed"
else
    echo "installing chromium (the documentation pages' browser test)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
fi
stage_end

stage_begin venv
if [[ -x $VENV/bin/python && -f $STAMP && "$(cat "$STAMP")" == "$(requirements_hash)" ]] &&
    "$VENV/bin/python" -c 'import fmpy, fmu_manipulation_toolbox, numpy, pytest, distributed, rpstudy' 2>/dev/null; then
    echo "reusing $VENV (requirements unchanged)"
else
    echo "building $VENV from $REQUIREMENTS"
    build_venv
fi
"$VENV/bin/python" --version
stage_end

stage_begin fmt
cargo fmt --all --check
# The fuzz crate is its own workspace (fuzz/Cargo.toml).
cargo fmt --manifest-path fuzz/Cargo.toml --check
# So is the peers' bench (benches/peers/Cargo.toml: diffsol and CVODE stay out of CI's builds; only
# its formatting is checked here).
cargo fmt --manifest-path benches/peers/Cargo.toml --check
stage_end

stage_begin clippy
cargo clippy --all-targets --workspace -- -D warnings
# Each packaged binary is built with one standard's feature alone: lint those builds too (an
# item only the other standard's exports use is dead code there).
for standard in fmi2 fmi3; do
    cargo clippy --lib --no-default-features --features "$standard" -- -D warnings
done
stage_end

stage_begin build
rm -rf "$FMU_DIR"
# fmu-build itself in the test profile: cargo-test compiles the same crates in that profile, so
# they compile once, not a second time with release's LTO and one codegen unit. The FMUs' libraries
# are release builds whatever fmu-build's profile: it compiles them with cargo build --release.
cargo build --profile suite -p fmu-build
export RP_FMU_BUILD=$ROOT/target/suite/fmu-build
"$RP_FMU_BUILD" build --out "$FMU_DIR"
for model in RPDrive FlexibleArm RPSystem RPRobot RPAxes fmi3/RPDrive fmi3/FlexibleArm fmi3/RPSystem fmi3/RPRobot fmi3/RPAxes; do
    if [[ ! -f $FMU_DIR/$model.fmu ]]; then
        echo "error: the build did not write $FMU_DIR/$model.fmu" >&2
        exit 1
    fi
done
ls -l "$FMU_DIR"
stage_end

stage_begin cargo-test
RP_FMU_DIR=$FMU_DIR cargo test --workspace --profile suite
stage_end

stage_begin valgrind
# The C-ABI workload under memcheck: 10 000 instantiate/free cycles, 0 errors, 0 bytes lost.
bash tests/valgrind.sh
stage_end

stage_begin asan
# The bad-call matrices, random call sequences and fuzz reproducers once more against the
# library built with AddressSanitizer: an out-of-bounds access or use after free the checks
# in the tests do not see is a failure here. Valgrind (above) runs the instantiate/step/state
# workload; this runs the error paths the matrices and sequences reach, which valgrind does not.
# The stable toolchain takes the sanitizer flag with RUSTC_BOOTSTRAP=1; --target keeps build
# scripts and proc macros uninstrumented; its own target directory keeps the normal build's.
# The two tests that bound a step budget's time to 10 s are skipped here: ASan runs the
# integrator 10-20 times slower (26 s measured); cargo-test runs them on the plain build.
RUSTC_BOOTSTRAP=1 RUSTFLAGS="-Zsanitizer=address" ASAN_OPTIONS=detect_odr_violation=0 \
    cargo test --profile suite --target x86_64-unknown-linux-gnu --target-dir target/asan \
    --test reliability --test fmi3_matrix --test fmi3_sequences --test fuzz_regressions -- \
    --skip a_step_beyond_the_step_budget --skip huge_steps_end_in_bounded_time
stage_end

stage_begin fuzz
# Each fuzz target for 30 s from its committed corpus, under ASan (tests/fuzz.sh).
bash tests/fuzz.sh
stage_end

stage_begin pytest
pytest_rc=0
RP_FMU_DIR=$FMU_DIR "$VENV/bin/python" -m pytest tests/python -q -p no:cacheprovider || pytest_rc=$?
if [[ $pytest_rc -eq 5 ]]; then
    echo "error: pytest collected no tests (exit 5): that is a failure here" >&2
fi
if [[ $pytest_rc -ne 0 ]]; then
    exit "$pytest_rc"
fi
stage_end
