#!/usr/bin/env bash
# Builds (incrementally, with clang, into build/fuzz) and runs every fuzz harness in fuzz/: the libFuzzer ones
# (fuzz/fuzz_*.cpp) and the atheris ones (fuzz/fuzz_*.py), each for --seconds (default 600; --smoke: 5).
# Seeds come from real files and messages (fuzz/make_seeds.py); each harness's corpus grows in
# build/fuzz/corpus/<harness> across runs. Exits non-zero if any harness crashed; crashing inputs are kept in
# build/fuzz/crashes/ (reproduce: build/fuzz/<harness> FILE, or .venv/bin/python fuzz/<harness>.py FILE).
# Inputs that once crashed a harness, fuzz/crashes-found/<harness>-*, run first as regression tests.
#
#   bash scripts/fuzz.sh [--seconds N] [--smoke] [HARNESS...]
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=$(realpath "${NICO_VENV:-.venv}")
export PATH=$VENV/bin:$PATH  # the venv's cmake and ninja, as the main build uses
OUT=build/fuzz
seconds=600
seed=()
harnesses=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --seconds) seconds=$2; shift 2 ;;
    --smoke) seconds=5; seed=(-seed=1); shift ;;  # a fixed seed: the suite's smoke repeats itself
    -h | --help) sed -n '2,8p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) harnesses+=("$1"); shift ;;
  esac
done
if [[ ${#harnesses[@]} -eq 0 ]]; then
  for f in fuzz/fuzz_*.cpp fuzz/fuzz_*.py; do harnesses+=("$(basename "${f%.*}")"); done
fi

command -v clang++ >/dev/null || { echo "fuzz.sh: no clang++ (scripts/setup.sh installs clang, libclang-rt-14-dev)" >&2; exit 1; }
mkdir -p "$OUT"
exec 9>"$OUT/.lock"
flock 9  # one fuzz build and run at a time in build/fuzz
start=$(date +%s)
if [[ ! -f $OUT/build.ninja ]]; then
  CC=clang CXX=clang++ cmake -S fuzz -B "$OUT" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPython_EXECUTABLE="$VENV/bin/python" >"$OUT/configure.log"
fi
nice cmake --build "$OUT" -j"$(nproc)" >"$OUT/build.log" || { tail -30 "$OUT/build.log"; exit 1; }
echo "fuzz: build $(($(date +%s) - start)) s"
"$VENV/bin/python" fuzz/make_seeds.py "$OUT/seeds"

# An allocation beyond 2 GB fails (std::bad_alloc, as on a robot's computer) instead of aborting under ASan (whose
# shadow memory for it alone would pass libFuzzer's 2 GB RSS limit); smaller ones that are used still hit the limit.
export ASAN_OPTIONS=allocator_may_return_null=1:max_allocation_size_mb=2048:${ASAN_OPTIONS:-}
export UBSAN_OPTIONS=print_stacktrace=1:${UBSAN_OPTIONS:-}
export OPENCV_LOG_LEVEL=ERROR
mkdir -p "$OUT/crashes" "$OUT/logs"
failed=()
for h in "${harnesses[@]}"; do
  if [[ -f fuzz/$h.py ]]; then
    cmd=("$VENV/bin/python" "fuzz/$h.py")
  else
    cmd=("$OUT/$h")
  fi
  mkdir -p "$OUT/corpus/$h"
  log=$OUT/logs/$h.log
  regressions=(fuzz/crashes-found/"$h"-*)
  if [[ -e ${regressions[0]} ]] && ! nice "${cmd[@]}" "${regressions[@]}" >"$log" 2>&1; then
    failed+=("$h")
    echo "fuzz: $h FAILED on a known crash in fuzz/crashes-found (log: $log)"
    grep -E -A3 'Running:|ERROR|runtime error|property violated|Uncaught Python exception' "$log" | head -20
    continue
  fi
  # -timeout: one input that takes 10 s stalls a 10 Hz controller, so it counts as a crash
  if nice "${cmd[@]}" -max_total_time="$seconds" "${seed[@]}" -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$OUT/crashes/$h-" "$OUT/corpus/$h" "$OUT/seeds/$h" >"$log" 2>&1; then
    echo "fuzz: $h ok ($(grep -o 'number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*$') inputs)"
  else
    failed+=("$h")
    echo "fuzz: $h FAILED (log: $log)"
    grep -E -A3 'ERROR|runtime error|property violated|Uncaught Python exception|Test unit written' "$log" | head -20
  fi
done
echo "fuzz: $(($(date +%s) - start)) s in all"
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: crashes in ${failed[*]}; inputs in $OUT/crashes/" >&2
  exit 1
fi
