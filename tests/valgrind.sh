#!/usr/bin/env bash
# Memcheck over the C ABI: runs the `valgrind_workload` test of tests/reliability.rs (10 000
# instantiate/free cycles with steps, FMU state get/set/free, serialize/deserialize and the
# error paths) and finding F5's test (FMU states freed with their instance) under valgrind, and
# fails on any memcheck error or any byte definitely lost.
#
#   tests/valgrind.sh            # 10 000 cycles
#   CYCLES=500 tests/valgrind.sh # fewer
#
# Installs valgrind with apt-get when it is missing and this runs as root.
set -euo pipefail
cd "$(dirname "$0")/.."

cycles="${CYCLES:-10000}"

if ! command -v valgrind >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "valgrind.sh: installing valgrind" >&2
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind >/dev/null
    else
        echo "valgrind.sh: valgrind is not installed (apt-get install valgrind)" >&2
        exit 1
    fi
fi

# Build the test binary and find it in cargo's JSON messages.
exe="$(cargo test --release --test reliability --no-run --message-format=json 2>/dev/null \
    | grep '"reason":"compiler-artifact"' \
    | grep '"name":"reliability"' \
    | grep -o '"executable":"[^"]*"' \
    | tail -n 1 | cut -d'"' -f4)"
if [ -z "$exe" ] || [ ! -x "$exe" ]; then
    echo "valgrind.sh: could not build or find the reliability test binary" >&2
    exit 1
fi

log="$(mktemp)"
trap 'rm -f "$log"' EXIT

# memcheck NAME PROOF: runs the ignored test NAME of the reliability binary under memcheck and
# fails on any error, any byte definitely lost, or a run that did not print PROOF and pass.
memcheck() {
    local name=$1 proof=$2 status=0
    RP_FMU_VALGRIND_CYCLES="$cycles" valgrind \
        --error-exitcode=1 \
        --leak-check=full \
        --errors-for-leak-kinds=definite \
        --show-leak-kinds=definite \
        --track-origins=yes \
        "$exe" --ignored --exact "$name" --test-threads=1 --nocapture \
        >"$log" 2>&1 || status=$?
    cat "$log"
    # Belt and braces: the exit code, the summary lines, and proof that the test ran.
    if [ "$status" -ne 0 ]; then
        echo "valgrind.sh: $name FAILED (exit $status)" >&2
        exit 1
    fi
    if ! grep -q "ERROR SUMMARY: 0 errors" "$log"; then
        echo "valgrind.sh: $name FAILED: memcheck reported errors" >&2
        exit 1
    fi
    if grep -q "definitely lost: [1-9]" "$log"; then
        echo "valgrind.sh: $name FAILED: memory definitely lost" >&2
        exit 1
    fi
    if ! grep -q "$proof" "$log" || ! grep -q "test result: ok. 1 passed" "$log"; then
        echo "valgrind.sh: $name FAILED: the test did not run to the end" >&2
        exit 1
    fi
}

echo "valgrind.sh: $cycles cycles of $exe under memcheck" >&2
memcheck valgrind_workload "valgrind workload: $cycles cycles done"
echo "valgrind.sh: OK: $cycles cycles, 0 errors, 0 bytes definitely lost"

# Finding F5: an FMU state the importer does not free must not outlive fmi2FreeInstance (FMI 2.0
# §2.1.5). Only memcheck can see the leak, so the test runs here.
memcheck finding_f5_free_instance_leaves_no_fmu_state_behind "F5: instance freed with a state held"
echo "valgrind.sh: OK: F5, fmi2FreeInstance frees the FMU states it handed out (0 bytes lost)"
