#!/usr/bin/env bash
# The README's test command: installs what is missing, builds with -Werror and runs every test.
# Also runs the suite once more under ASan + UBSan. Exit status 0 only if everything passed.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"
JOBS="${JOBS:-$(nproc)}"

"$ROOT/tools/setup-debian.sh"

run_suite() {  # run_suite BUILD_DIR CMAKE_ARGS...
  local dir="$1"; shift
  cmake -S "$ROOT" -B "$dir" -G Ninja -DDACVOX_WERROR=ON "$@" >/dev/null
  cmake --build "$dir" -j "$JOBS"
  (cd "$dir" && MESA_SHADER_CACHE_DIR="$dir/mesa-cache" ctest --output-on-failure -j "$JOBS")
}

echo "== build and test (gcc, RelWithDebInfo, -Werror)"
run_suite "$ROOT/build/ci" -DCMAKE_BUILD_TYPE=RelWithDebInfo

echo "== build and test (ASan + UBSan)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_suite "$ROOT/build/ci-asan" -DCMAKE_BUILD_TYPE=Debug -DDACVOX_SANITIZE=ON -DDACVOX_BUILD_BENCH=OFF
