#!/usr/bin/env bash
# Memcheck over the C ABI: runs the `valgrind_workload` test of tests/reliability.rs (FMI 2.0)
# and `valgrind_workload_fmi3` of tests/fmi3.rs (FMI 3.0: CS, CS with Event Mode and
# intermediate update, ME), each 10 000 instantiate/free cycles with steps, FMU state
# get/set/free, serialize/deserialize and the error paths, and finding F5's test (FMU states
# freed with their instance), under valgrind, and fails on any memcheck error or any byte
# definitely lost.
#
#   tests/valgrind.sh                     # 10 000 cycles
#   CYCLES=500 tests/valgrind.sh          # fewer
#   TRACK_ORIGINS=yes tests/valgrind.sh   # name where an uninitialised value came from
#
# The three runs go side by side (memcheck is single-threaded: on two cores that halves the
# stage), and --track-origins is off unless asked for: it finds no more errors, only explains
# them, at about 1.5 x the time (8.5 against 5.8 s for 1 000 cycles here).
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

track_origins="${TRACK_ORIGINS:-no}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The executable of test binary `$1`, built if needed with the suite's profile (the cargo-test
# stage has built it already; found in cargo's JSON messages).
test_exe() {
    local test="$1" exe
    exe="$(cargo test --profile suite --test "$test" --no-run --message-format=json 2>/dev/null \
        | grep '"reason":"compiler-artifact"' \
        | grep "\"name\":\"$test\"" \
        | grep -o '"executable":"[^"]*"' \
        | tail -n 1 | cut -d'"' -f4)"
    if [ -z "$exe" ] || [ ! -x "$exe" ]; then
        echo "valgrind.sh: could not build or find the $test test binary" >&2
        exit 1
    fi
    echo "$exe"
}

# Runs test `$2` of executable `$1` under memcheck, its output in $work/`$3`.log and its exit
# status in $work/`$3`.status.
run_memcheck() {
    local exe="$1" name="$2" tag="$3" status=0
    echo "valgrind.sh: $cycles cycles of $exe $name under memcheck" >&2
    RP_FMU_VALGRIND_CYCLES="$cycles" valgrind \
        --error-exitcode=1 \
        --leak-check=full \
        --errors-for-leak-kinds=definite \
        --show-leak-kinds=definite \
        --track-origins="$track_origins" \
        "$exe" --ignored --exact "$name" --test-threads=1 --nocapture \
        >"$work/$tag.log" 2>&1 || status=$?
    echo "$status" >"$work/$tag.status"
}

# Prints run `$2`'s log and fails unless it is clean; `$3` is a line only a complete run prints.
check_memcheck() {
    local name="$1" tag="$2" proof="$3" log="$work/$2.log" status
    status="$(cat "$work/$tag.status")"
    cat "$log"
    # Belt and braces: the exit code, the summary lines, and proof that the workload ran.
    local failed=""
    if [ "$status" -ne 0 ]; then
        failed="exit $status"
    elif ! grep -q "ERROR SUMMARY: 0 errors" "$log"; then
        failed="memcheck reported errors"
    elif grep -q "definitely lost: [1-9]" "$log"; then
        failed="memory definitely lost"
    elif ! grep -q "$proof" "$log" \
        || ! grep -q "test result: ok. 1 passed" "$log"; then
        failed="the workload did not run to the end"
    fi
    if [ -n "$failed" ]; then
        echo "valgrind.sh: FAILED ($name): $failed" >&2
        exit 1
    fi
    echo "valgrind.sh: OK ($name): $cycles cycles, 0 errors, 0 bytes definitely lost"
}

reliability="$(test_exe reliability)"
fmi3="$(test_exe fmi3)"
run_memcheck "$reliability" valgrind_workload fmi2 &
run_memcheck "$fmi3" valgrind_workload_fmi3 fmi3 &
# Finding F5: an FMU state the importer does not free must not outlive fmi2FreeInstance (FMI 2.0
# §2.1.5). Only memcheck can see the leak, so the test runs here.
run_memcheck "$reliability" finding_f5_free_instance_leaves_no_fmu_state_behind f5 &
wait
check_memcheck valgrind_workload fmi2 "valgrind workload: $cycles cycles done"
check_memcheck valgrind_workload_fmi3 fmi3 "valgrind workload (FMI 3.0): $cycles cycles done"
check_memcheck finding_f5_free_instance_leaves_no_fmu_state_behind f5 \
    "F5: instance freed with a state held"
