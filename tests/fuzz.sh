#!/usr/bin/env bash
# Coverage-guided fuzzing under AddressSanitizer (issue 25): builds the five cargo-fuzz targets
# of fuzz/ with libFuzzer and ASan and runs each from its committed corpus for a while, at most
# two at a time; fails on any crash, sanitizer report, leak, timeout or out-of-memory, and
# prints the input that caused it (replay it with `fuzz/target/.../release/<target> <file>`,
# or add it to fuzz/corpus/<target>/ and run `cargo test --test fuzz_regressions`).
#
#   tests/fuzz.sh                        # 30 s per target (the test command's stage)
#   FUZZ_SECONDS=1200 tests/fuzz.sh      # longer
#   tests/fuzz.sh calls_fmi3 fmu_state   # some targets
#
# cargo-fuzz (pinned) is installed from crates.io into target/tools on first use, as the
# portable linker is (fmu-build/src/packaging/portable.rs). The stable toolchain builds the targets:
# RUSTC_BOOTSTRAP=1 lets it take the sanitizer flags, and the ASan runtime ships with it
# (lib/rustlib/x86_64-unknown-linux-gnu/lib/librustc-stable_rt.asan.a). New inputs go to
# target/fuzz-corpus/<target>/ (kept between runs, never committed), reports to
# target/fuzz-artifacts/<target>/ and the logs to target/fuzz-logs/.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

CARGO_FUZZ_VERSION=0.13.2
TOOLS=$ROOT/target/tools
SECONDS_EACH=${FUZZ_SECONDS:-30}
ALL=(fmu_state calls_fmi2 calls_fmi3 model_description fmu_archive)
if [[ $# -gt 0 ]]; then
    TARGETS=("$@")
else
    TARGETS=("${ALL[@]}")
fi

# cargo-fuzz into target/tools, once per version; a lock lets concurrent runs wait for one
# install (flock(2), the same lock portable.rs takes on install.lock).
mkdir -p "$TOOLS"
stamp=$TOOLS/cargo-fuzz.installed
(
    flock 9
    if [[ ! -x $TOOLS/bin/cargo-fuzz || "$(cat "$stamp" 2>/dev/null)" != "$CARGO_FUZZ_VERSION" ]]; then
        echo "fuzz.sh: installing cargo-fuzz $CARGO_FUZZ_VERSION from crates.io into $TOOLS (once)"
        rm -f "$stamp"
        cargo install --locked --quiet --root "$TOOLS" "cargo-fuzz@$CARGO_FUZZ_VERSION"
        echo "$CARGO_FUZZ_VERSION" >"$stamp"
    fi
) 9>"$TOOLS/install.lock"

export RUSTC_BOOTSTRAP=1
(cd fuzz && "$TOOLS/bin/cargo-fuzz" build -O)
bin=$ROOT/fuzz/target/x86_64-unknown-linux-gnu/release

# Per-target options: the XML dictionary for the description parser, room for a whole state,
# and the time one input may take. A call of the C ABI may run the integrator's whole step
# budget (10^6 internal steps, the FMU's bound on one call): 3 to 11 s in a release build and
# over 2 minutes under ASan on a loaded machine (tests/fuzz_regressions.rs, finding 3), so
# those targets get 300 s; a hang is still one.
options() {
    case $1 in
    model_description) echo "-dict=$ROOT/fuzz/xml.dict -max_len=65536 -timeout=20" ;;
    fmu_archive) echo "-max_len=65536 -timeout=20" ;;
    fmu_state) echo "-max_len=8192 -timeout=300" ;;
    *) echo "-timeout=300" ;;
    esac
}

# Runs target $1 for SECONDS_EACH; its log in target/fuzz-logs/$1.log, its exit status in
# target/fuzz-logs/$1.status.
run_target() {
    local t=$1 status=0
    mkdir -p "target/fuzz-corpus/$t" "target/fuzz-artifacts/$t" target/fuzz-logs
    # shellcheck disable=SC2046
    ASAN_OPTIONS=detect_odr_violation=0 "$bin/$t" \
        -max_total_time="$SECONDS_EACH" -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="target/fuzz-artifacts/$t/" $(options "$t") \
        "target/fuzz-corpus/$t" "fuzz/corpus/$t" >"target/fuzz-logs/$t.log" 2>&1 || status=$?
    echo "$status" >"target/fuzz-logs/$t.status"
}

failed=()
for ((i = 0; i < ${#TARGETS[@]}; i += 2)); do
    pair=("${TARGETS[@]:i:2}")
    for t in "${pair[@]}"; do
        echo "fuzz.sh: $t for $SECONDS_EACH s"
        run_target "$t" &
    done
    wait
    for t in "${pair[@]}"; do
        log=target/fuzz-logs/$t.log
        status=$(cat "target/fuzz-logs/$t.status")
        last=$(grep -E '^#[0-9]+' "$log" | tail -n 1 || true)
        execs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}' || true)
        echo "fuzz.sh: $t: exit $status, ${execs:-?} executions; last: $last"
        if [[ $status -ne 0 ]]; then
            failed+=("$t")
            grep -E 'panicked|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|SUMMARY|Test unit written|ALARM' "$log" | head -n 20 >&2 || true
            tail -n 40 "$log" >&2
        fi
    done
done
if [[ ${#failed[@]} -gt 0 ]]; then
    echo "fuzz.sh: FAILED: ${failed[*]} (inputs in target/fuzz-artifacts/, logs in target/fuzz-logs/)" >&2
    exit 1
fi
echo "fuzz.sh: OK: ${TARGETS[*]}, $SECONDS_EACH s each, no crash"
