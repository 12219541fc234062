#!/bin/sh
# A short run of every libFuzzer harness (tests/fuzz): builds them in
# build-fuzz (clang, -fsanitize=fuzzer,address,undefined), replays the
# seeds and every saved crash input, then fuzzes each for FUZZ_SMOKE_SECONDS
# (default 3) from the seeds.  `make fuzz` is the long run.  clang and its libFuzzer come
# from .ci/setup (packages clang, libclang-rt-14-dev), so this never skips.
secs=${FUZZ_SMOKE_SECONDS:-3}
cd "$(dirname "$0")/../.." || exit 1
log=$(mktemp) || exit 1
# the suite runs from a make recipe: its jobserver is not ours
if ! env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s --no-print-directory fuzz-build \
        >"$log" 2>&1; then
    echo "not ok: make fuzz-build failed:"; sed 's/^/  | /' "$log" | tail -20
    rm -f "$log"
    echo "0 passed, 1 failed"; exit 1
fi
rm -f "$log"
# a fresh work corpus: the one `make fuzz` grows takes long to replay
work=$(mktemp -d) || exit 1
FUZZ_WORK=$work FUZZ_SECONDS=$secs sh tests/fuzz/run.sh build-fuzz
st=$?
rm -rf "$work"
exit $st
