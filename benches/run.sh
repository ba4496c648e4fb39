#!/usr/bin/env bash
# The side-by-side benchmark (issue 8): one command, one table.
#
#   bash benches/run.sh
#
# 1. builds the FMUs into target/bench/fmus (fmu-build build, as CI does);
# 2. runs the native side, `cargo bench --bench native` (benches/native.rs): the FMU's binary
#    driven through its C ABI by a lean loop, the reference run, the rhs and DoStep timings, two
#    threads, the allocation count; it writes target/bench/native.json (its own report goes to
#    target/bench/native.log);
# 3. builds and runs the peers' bench (benches/peers, its own workspace; issue 33): the model's
#    own right-hand side under ode_solvers, diffsol and CVODE (Debian's libsundials-dev, installed
#    here when missing, as tests/run_all.sh installs libtbb12) and C fmusim on the FMU's model
#    exchange interface, each next to row 1 in one process; `--json` writes
#    target/bench/peers.json and the series into target/bench/peers/. C fmusim is the binary
#    FMUSIM names, else `fmusim` on PATH; without one its rows are skipped with that reason
#    (its source is on GitHub only, not in a registry, and its CVODE code needs SUNDIALS 7
#    where Debian has 6.4.1, so this script cannot build it);
# 4. runs benches/compare.py in the virtual environment .venv-bench (FMPy co-simulation, FMPy
#    model exchange with CVODE, SciPy solve_ivp on a Python port of the equations, and the
#    peers' rows from benches/peer_rows.py), which prints the table. It interleaves: each of its
#    passes runs the bench binary's quick `--round` (row 1, one rhs, one thread against two),
#    the peers' `--round` and then every Python row once, so each ratio pairs measurements of
#    the same moment; it reports medians with their spread, and repeats whole runs until two in
#    a row agree within 10 % (options: --rounds, --agree, --max-runs; --no-python leaves out
#    rows 2-4, the longest part of a pass).
#
# 5. times every DoStep of RPSystem with the adaptive default (DOP853) and with solver.method =
#    fixed at communication steps 1e-4 and 1e-5 s (`fmu-build run --timing`, each DoStep's
#    fastest of 5 runs): median, 99 %, 99.9 %, the worst DoStep and its share of the real-time
#    budget (worst / step); see realtime_latency below.
#
# .venv-bench is made from benches/requirements.txt and reused while the stamp file in it holds
# that file's sha256. Set PYTHON to choose the interpreter that creates it (default: python3).
# A benchmark, not a test: it asserts nothing about times. Run it on a quiet machine: every
# other process on the two cores shows in the numbers (the two-thread row most of all).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$PWD
PYTHON=${PYTHON:-python3}
VENV=$ROOT/.venv-bench
REQUIREMENTS=$ROOT/benches/requirements.txt
STAMP=$VENV/.requirements.sha256
OUT=$ROOT/target/bench
FMU_DIR=$OUT/fmus

# The real-time rows (issue 29): the latency distribution of every DoStep of $1 (an RPSystem
# FMU), the same direct start at 50 Hz as the other rows, for both methods and both steps.
realtime_latency() {
    local fmu=$1 step method label
    echo
    echo "Real time: RPSystem (FMI 2.0), direct start at 50 Hz, 1 s; every DoStep timed around the C call, each DoStep's fastest of 5 runs (fmu-build run --timing --repeat 5)"
    for step in 1e-4 1e-5; do
        for method in 2 3; do
            if [[ $method == 2 ]]; then label="adaptive (dop853)"; else label="fixed (h_fixed 5e-5)"; fi
            echo "$label, step $step:"
            cargo run --release -q -p fmu-build -- run "$fmu" --set supply.f=50 --set solver.method=$method \
                --step $step --output motor.speed --timing --repeat 5 | sed -n '/^DoStep latency/,$p'
        done
    done
}

mkdir -p "$OUT"
hash_of() { sha256sum "$REQUIREMENTS" | cut -d' ' -f1; }
if [[ -x $VENV/bin/python && -f $STAMP && "$(cat "$STAMP")" == "$(hash_of)" ]]; then
    :
else
    echo "building $VENV from $REQUIREMENTS" >&2
    rm -rf "$VENV"
    if ! "$PYTHON" -m venv "$VENV"; then
        # Debian's python3 without python3-venv has no ensurepip.
        rm -rf "$VENV"
        "$PYTHON" -m venv --without-pip "$VENV"
        "$PYTHON" -m pip --python "$VENV/bin/python" install --no-input --disable-pip-version-check \
            -q -r "$REQUIREMENTS" >&2
    else
        "$VENV/bin/python" -m pip install --no-input --disable-pip-version-check -q \
            -r "$REQUIREMENTS" >&2
    fi
    hash_of >"$STAMP"
fi

echo "building the FMUs into $FMU_DIR" >&2
cargo run --release -q -p fmu-build -- build --out "$FMU_DIR" >"$OUT/build.log" 2>&1 ||
    { cat "$OUT/build.log" >&2; exit 1; }

echo "native side (cargo bench --bench native), report in $OUT/native.log" >&2
RP_FMU_DIR=$FMU_DIR cargo bench -q --bench native -- --json "$OUT/native.json" >"$OUT/native.log" 2>&1 ||
    { cat "$OUT/native.log" >&2; exit 1; }
# The binary cargo just ran, for the interleaved rounds.
NATIVE_BIN=$(cargo bench -q --bench native --no-run --message-format=json 2>/dev/null |
    "$VENV/bin/python" -c 'import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "native" and m.get("executable"):
        print(m["executable"])')
[[ -x $NATIVE_BIN ]] || { echo "error: no bench binary found for --round" >&2; exit 1; }

if ! dpkg-query -W -f='${Status}' libsundials-dev 2>/dev/null | grep -q 'install ok installed'; then
    echo "installing libsundials-dev (CVODE for the peers' bench)" >&2
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libsundials-dev >/dev/null
fi
echo "peers' bench (benches/peers), report in $OUT/peers.log" >&2
PEERS_MANIFEST=$ROOT/benches/peers/Cargo.toml
cargo build --release -q --manifest-path "$PEERS_MANIFEST" >"$OUT/peers.log" 2>&1 ||
    { cat "$OUT/peers.log" >&2; exit 1; }
PEERS_BIN=$ROOT/benches/peers/target/release/rp-peers
if [[ -z ${FMUSIM:-} ]] && command -v fmusim >/dev/null 2>&1; then
    FMUSIM=$(command -v fmusim)
fi
if [[ -n ${FMUSIM:-} ]]; then
    export FMUSIM
fi
RP_FMU_DIR=$FMU_DIR "$PEERS_BIN" --json "$OUT/peers.json" --series "$OUT/peers" >>"$OUT/peers.log" 2>&1 ||
    { cat "$OUT/peers.log" >&2; exit 1; }

echo "Python side (FMPy, SciPy) and the peers, interleaved with native rounds" >&2
"$VENV/bin/python" "$ROOT/benches/compare.py" --native "$OUT/native.json" --native-bin "$NATIVE_BIN" \
    --fmu "$FMU_DIR/RPSystem.fmu" --peers "$OUT/peers.json" --peers-bin "$PEERS_BIN" "$@"

realtime_latency "$FMU_DIR/RPSystem.fmu"
