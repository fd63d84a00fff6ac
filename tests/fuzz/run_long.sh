#!/bin/sh
# The long fuzz run of one target (issue 5: at least 10 million executions):
#   tests/fuzz/run_long.sh BUILD_DIR NAME [MAX_SECONDS] [WORKERS] [RUNS]
# RUNS (10000000 unless told): the executions of this run, over all workers; a
# campaign that cannot run in one go (a host that stops after a few hours) runs
# the rest later on the same corpus with RUNS = what is left.
# BUILD_DIR is a clang build with -DUKMS_BUILD_FUZZ=ON -DUKMS_SANITIZE=address,undefined
# (see CMakeLists.txt here: every target gets -fsanitize=address,undefined
# -fno-sanitize-recover=all, so a UBSan finding aborts). New inputs go to
# BUILD_DIR/logs/corpus-NAME, the seed corpus in the tree is read only; findings to
# BUILD_DIR/logs/artifacts-NAME/; the log, with libFuzzer's final stats and
# /usr/bin/time -v (wall time, peak RSS), to BUILD_DIR/logs/fuzz-NAME.log.
# WORKERS > 1 runs that many fuzzing processes on one corpus (libFuzzer's -jobs), the
# runs counted over all of them. Run one target at a time on a shared machine. Linux
# first shares the CPU equally between sessions (autogroups), and nice counts only
# within one: a fuzzer started with setsid keeps half the CPU against a build in
# another session, whatever its nice value. Renice a whole group instead: echo 19 >
# /proc/self/autogroup in the shell that builds leaves the fuzzer the cores, echo 19
# > /proc/PID/autogroup with a fuzzer's PID gives them to the build.
set -e
build=$(cd "$1" && pwd); name=$2; secs=${3:-0}; workers=${4:-1}; total=${5:-10000000}
case $total in '' | *[!0-9]*) echo "run_long.sh: RUNS must be a whole number, not '$total'" >&2; exit 1 ;; esac
src=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$build/logs/corpus-$name" "$build/logs/artifacts-$name"
cd "$build/logs"
# malloc_context_size=10: ASan keeps every distinct allocation stack for good; with
# the default 30 frames, yaml-cpp's recursion on nested inputs grew the process by
# ~2 KB per execution (1 GB after 220,000) towards the 2 GB limit. The long run keeps
# no allocation stacks at all (0), a sixth faster and a fifth of the memory; a finding
# keeps its reproducer in artifacts-NAME/, and tests/fuzz/replay (or the fuzz binary
# with the file as argument and the default ASAN_OPTIONS) prints the full stacks.
# quarantine_size_mb=16: freed memory still waits 16 MB of later frees before reuse
# (one execution frees far less, so a use after free within it is still caught);
# the default 256 MB quarantine made recycling cold chunks a tenth of the time and
# held each process at ~470 MB instead of ~85 MB.
export ASAN_OPTIONS=detect_leaks=1:malloc_context_size=0:quarantine_size_mb=16
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
date -u +"start %FT%TZ" > "fuzz-$name.log"
status=0
# WORKERS > 1: that many independent fuzzing processes (-jobs), each doing its share
# of the 10 M executions over the whole corpus and picking up what the others add
# to corpus-NAME; each logs to fuzz-NAME-JOB.log, libFuzzer's main process to
# fuzz-NAME.log. Not fork mode: its jobs restart every few minutes from a subset of
# sqrt(N) corpus files and spend their time finding the rest again (an 86 s job of
# fuzz-cell_yaml logged 361 NEW and 352 REDUCE), so inputs that only the whole corpus
# leads to are seldom reached: two workers found an alias amplification within 30,000
# executions that 2.27 M fork-mode executions had not. On two cores both modes make
# about 700 executions/s. With the flags passed to every job, -seed=1 would give each
# the same mutations, so there each seeds itself.
mode="-seed=1"
runs=$total
if [ "$workers" -gt 1 ]; then
  runs=$(( (total + workers - 1) / workers ))
  mode="-jobs=$workers -workers=$workers"
fi
# -entropic=0: over the grown corpus, entropic scheduling's feature-frequency
# bookkeeping took a third of the time (perf); the mutations are the same.
/usr/bin/time -v "$build/bin/fuzz-$name" $mode -runs=$runs -max_total_time="$secs" -max_len=8192 -timeout=10 \
  -entropic=0 \
  -rss_limit_mb=2048 -detect_leaks=1 -print_final_stats=1 -artifact_prefix="artifacts-$name/" \
  "corpus-$name" "$src/corpus/$name" >> "fuzz-$name.log" 2>&1 || status=$?
# The jobs' logs (fuzz-JOB.log in this folder) under the target's name.
if [ "$workers" -gt 1 ]; then
  for j in $(seq 0 $((workers - 1))); do
    [ -f "fuzz-$j.log" ] && mv "fuzz-$j.log" "fuzz-$name-$j.log"
  done
fi
echo "exit $status" >> "fuzz-$name.log"
date -u +"end %FT%TZ" >> "fuzz-$name.log"
exit $status
