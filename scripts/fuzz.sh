#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan, OpenMesh's Core
# compiled from Debian's source) and runs them:
#   scripts/fuzz.sh [--seconds S] [--jobs J] [--seed N] [--replay-only] [TARGET...]
#   scripts/fuzz.sh --gate [--jobs J] [TARGET...]
# First every input of fuzz/regressions/TARGET is replayed (seconds), then
# each target fuzzes for S seconds (default 30), J at a time (default: the
# number of cores), from fuzz/corpus/TARGET plus what earlier runs found
# (build/fuzz/work/TARGET). A crash, hang (over 10 s per input), leak, OOM
# (over 2 GiB) or sanitizer report fails the script, which prints the
# reproducer's path; add the reproducer to fuzz/regressions/TARGET once the
# bug is fixed. Each run's log is build/fuzz/logs/TARGET.log. --seed fixes
# libFuzzer's random seed (by hand, leave it out to explore).
#
# --gate is CI's run, the same on every machine: each target executes a
# fixed number of inputs (about 30 s each on a 2-core machine, the table
# below) from seed 1, from the committed corpus only (a fresh output
# directory), with address-space randomisation off and without libFuzzer's
# comparison-guided mutations (-use_cmp=0: the compared values include
# addresses, which differ with the checkout's path and the environment).
# Measured: two runs of read_ply diverged after 13,000 inputs with ASLR on;
# with it off, builds in two checkouts still ended 3,343 and 3,262 features
# apart; without use_cmp they agreed to the last feature (and run_one
# below starts each fuzzer alike: minimal environment, relative paths). So a gate that
# passes here passes in CI, and one that fails in CI fails here with the
# same reproducer. A run is still cut at 3x its 30 s should a machine be
# much slower.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"

seconds=30
jobs="$(nproc)"
seed=0
replay_only=0
gate=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --replay-only) replay_only=1; shift ;;
    --gate) gate=1; seed=1; shift ;;
    -*) echo "fuzz.sh: unknown option '$1'" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
all_targets=(read_obj read_off read_ply read_stl read_gltf read_glb fit slerp path)
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")

build="$root/build/fuzz"
mkdir -p "$build/src" "$build/logs" "$build/artifacts" "$build/work"

# OpenMesh's source, the version Debian ships (deb-src, see install-deps.sh).
openmesh_src="$(ls -d "$build"/src/openmesh-*/ 2>/dev/null | head -n1 || true)"
if [ -z "$openmesh_src" ]; then
  (cd "$build/src" && apt-get source -qq openmesh >/dev/null 2>&1) || {
    echo "fuzz.sh: 'apt-get source openmesh' failed: run scripts/install-deps.sh --fuzz (it enables Debian's source packages)" >&2
    exit 1
  }
  openmesh_src="$(ls -d "$build"/src/openmesh-*/ | head -n1)"
fi

flags="-g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DPOSETWEEN_BUILD_FUZZERS=ON -DPOSETWEEN_OPENMESH_SOURCE="$openmesh_src" \
      -DPOSETWEEN_BUILD_TESTS=OFF -DPOSETWEEN_BUILD_EXAMPLES=OFF -DPOSETWEEN_INSTALL=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null

dict_of() {  # the target's dictionary in fuzz/dict, if it has one
  case "$1" in
    read_gltf|read_glb) echo "gltf.dict" ;;
    read_*) echo "${1#read_}.dict" ;;
    *) echo "" ;;
  esac
}
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

# 1. Replay every regression and corpus input, each within a tenth of the
# 10 s per-input timeout (the gate is only deterministic when no input is
# near it: a busy machine must not turn a slow input into a finding).
status=0
budget_ms=1000
for t in "${targets[@]}"; do
  files=()
  for dir in "$root/fuzz/regressions/$t" "$root/fuzz/corpus/$t"; do
    [ -d "$dir" ] && while IFS= read -r -d '' f; do files+=("$f"); done < <(find "$dir" -type f -print0 | sort -z)
  done
  if [ ${#files[@]} -eq 0 ]; then echo "fuzz.sh: $t: no committed inputs"; continue; fi
  if "$build/fuzz/fuzz_$t" -timeout=10 -rss_limit_mb=2048 "${files[@]}" >"$build/logs/$t.replay.log" 2>&1; then
    slowest="$(sed -n 's/^Executed \(.*\) in \([0-9]*\) ms$/\2 \1/p' "$build/logs/$t.replay.log" | sort -n | tail -n1)"
    if [ -n "$slowest" ] && [ "${slowest%% *}" -gt "$budget_ms" ]; then
      echo "fuzz.sh: $t: ${slowest#* } takes ${slowest%% *} ms, over the budget of $budget_ms ms (a tenth of the timeout)" >&2
      status=1
    else
      echo "fuzz.sh: $t: ${#files[@]} committed inputs pass, the slowest in ${slowest%% *} ms"
    fi
  else
    echo "fuzz.sh: $t: a committed input fails; see $build/logs/$t.replay.log:" >&2
    grep -E "^Running: |ERROR|FUZZ_CHECK|SUMMARY" "$build/logs/$t.replay.log" | tail -5 >&2
    status=1
  fi
done
[ "$replay_only" -eq 1 ] && exit "$status"
[ "$status" -eq 0 ] || exit "$status"

# 2. Fuzz each target for $seconds (or, in the gate, for its run count),
# $jobs at a time.
gate_runs() {  # inputs per target in the gate: about 30 s each, measured on this 2-core machine
  case "$1" in
    read_obj) echo 400000 ;; read_off) echo 800000 ;; read_ply) echo 300000 ;; read_stl) echo 800000 ;;
    read_gltf) echo 150000 ;; read_glb) echo 200000 ;; fit) echo 1000000 ;; slerp) echo 6000000 ;; path) echo 60000 ;;
  esac
}
no_aslr=""
if [ "$gate" -eq 1 ]; then
  if setarch "$(uname -m)" -R true 2>/dev/null; then
    no_aslr="setarch $(uname -m) -R"
  else
    echo "fuzz.sh: cannot turn address-space randomisation off here (setarch -R); the gate runs, but not bit for bit as elsewhere" >&2
  fi
fi
run_one() {
  # The fuzzer runs in $build with paths relative to it, and in the gate
  # with a minimal environment: argv and the environment sit at the top of
  # the stack, and libFuzzer's stack-depth features see where the stack
  # starts (measured: a 3,000-byte variable in the environment turned
  # slerp's 432 features into 434). So the gate's process starts the same
  # in any checkout.
  local t="$1" dict out r=../..
  dict="$(dict_of "$t")"
  out="work/$t"
  [ "$gate" -eq 1 ] && { out="gate/$t"; rm -rf "${build:?}/$out"; }
  mkdir -p "$build/$out" "$build/artifacts/$t"
  local args=(-timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 -reload=0
              -seed="$seed" -artifact_prefix="artifacts/$t/")
  local env_cmd=()
  if [ "$gate" -eq 1 ]; then
    args+=(-runs="$(gate_runs "$t")" -max_total_time="$((3 * seconds))" -use_cmp=0)
    env_cmd=(env -i PATH=/usr/bin:/bin ASAN_OPTIONS="$ASAN_OPTIONS" UBSAN_OPTIONS="$UBSAN_OPTIONS")
  else
    args+=(-max_total_time="$seconds")
  fi
  [ -n "$dict" ] && args+=(-dict="$r/fuzz/dict/$dict")
  local seeds=("$out")
  [ -d "$root/fuzz/corpus/$t" ] && seeds+=("$r/fuzz/corpus/$t")
  [ -d "$root/fuzz/regressions/$t" ] && seeds+=("$r/fuzz/regressions/$t")
  local t0=$SECONDS
  # shellcheck disable=SC2086  # no_aslr is empty or three words
  if (cd "$build" && "${env_cmd[@]}" $no_aslr "./fuzz/fuzz_$t" "${args[@]}" "${seeds[@]}") >"$build/logs/$t.log" 2>&1; then
    local execs cov ft
    execs="$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/logs/$t.log" | grep -o '[0-9]*$' || true)"
    cov="$(grep -o 'cov: [0-9]*' "$build/logs/$t.log" | tail -n1 | grep -o '[0-9]*' || true)"
    ft="$(grep -o 'ft: [0-9]*' "$build/logs/$t.log" | tail -n1 | grep -o '[0-9]*' || true)"
    echo "fuzz.sh: $t: $((SECONDS - t0)) s, ${execs:-?} executions, coverage ${cov:-?} edges, ${ft:-?} features, no finding"
  else
    local repro
    repro="$(grep -o "Test unit written to .*" "$build/logs/$t.log" | tail -n1 | sed 's/Test unit written to //' || true)"
    [ -n "$repro" ] && repro="$build/$repro" || repro="see the log"
    echo "fuzz.sh: $t: FINDING; reproducer: $repro; log: $build/logs/$t.log" >&2
    grep -E "ERROR|FUZZ_CHECK|SUMMARY|runtime error" "$build/logs/$t.log" | head -5 >&2
    return 1
  fi
}
export -f run_one dict_of gate_runs
export build root seconds seed gate no_aslr
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}' || status=1
exit "$status"
