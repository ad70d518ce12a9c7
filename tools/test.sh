#!/usr/bin/env bash
# The README's test command: installs what is missing, builds with -Werror and runs every test.
# Also runs the suite once more under ASan + UBSan, once built without GPU support, the
# threaded CPU tests under TSan, then a short fuzz run of clang-built fuzz targets. Exit status
# 0 only if everything passed.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"
JOBS="${JOBS:-$(nproc)}"

"$ROOT/tools/setup-debian.sh"

# run_suite BUILD_DIR CMAKE_ARGS...   TEST_ENV: extra VAR=value words for ctest; ONLY: test
# names (space-separated) to build and run instead of all of them
run_suite() {
  local dir="$1"; shift
  local targets=() select=()
  if [ -n "${ONLY:-}" ]; then
    read -ra targets <<<"$ONLY"
    select=(-R "^($(echo $ONLY | tr ' ' '|'))\$")
    targets=(--target "${targets[@]}")
  fi
  cmake -S "$ROOT" -B "$dir" -G Ninja -DDACVOX_WERROR=ON "$@" >/dev/null
  cmake --build "$dir" -j "$JOBS" "${targets[@]}"
  (cd "$dir" && env ${TEST_ENV:-} MESA_SHADER_CACHE_DIR="$dir/mesa-cache" ctest --output-on-failure -j "$JOBS" "${select[@]}")
}

echo "== build and test (gcc, RelWithDebInfo, -Werror, examples)"
# The examples' tests (tests/examples) run the viewer under xvfb-run -a and the headless
# example on EGL surfaceless / OSMesa, and build examples/embed against cmake --install.
run_suite "$ROOT/build/ci" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDACVOX_BUILD_EXAMPLES=ON

echo "== Python binding (pip install . into build/python-venv, pytest)"
# One venv, reused; the extension's CMake build is kept in build/python-build. PyPI only.
PY_VENV="$ROOT/build/python-venv"
if [ ! -x "$PY_VENV/bin/python" ]; then python3 -m venv "$PY_VENV"; fi
"$PY_VENV/bin/python" -m pip install -q scikit-build-core pybind11 numpy pytest
CMAKE_BUILD_PARALLEL_LEVEL="$JOBS" "$PY_VENV/bin/python" -m pip install -q --no-build-isolation \
  -Cbuild-dir="$ROOT/build/python-build" "$ROOT"
# The CLI of the suite above is the reference for the round-trip tests. Any pytest failure,
# pytest's exit 5 (no test collected) included, stops this script (set -e).
(cd "$ROOT/build" && DACVOX_CLI="$ROOT/build/ci/tools/cli/dacvox" \
  "$PY_VENV/bin/python" -m pytest -q -p no:cacheprovider "$ROOT/bindings/python/tests")

echo "== build and test (ASan + UBSan)"
# Mesa 22.3.6-1+deb12u2's EGL unloads its llvmpipe driver at eglTerminate, so LeakSanitizer can
# no longer scan the driver's globals and reports what they still point to as leaks ("<unknown
# module>", realloc). Preloading the driver keeps it mapped; then nothing is reported.
TEST_ENV=""
SWRAST=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
if [ -f "$SWRAST" ]; then TEST_ENV="LD_PRELOAD=$SWRAST"; fi
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:verify_asan_link_order=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  TEST_ENV="$TEST_ENV" run_suite "$ROOT/build/ci-asan" -DCMAKE_BUILD_TYPE=Debug -DDACVOX_SANITIZE=ON -DDACVOX_BUILD_BENCH=OFF

echo "== build and test without GPU support (-DDACVOX_BUILD_GPU=OFF, -Werror): GPU tests skip"
# What a machine without EGL/OSMesa development files builds: the CLI without --gpu, the GPU
# tests skipping (exit 77). A function used only with the GPU once broke this build.
run_suite "$ROOT/build/ci-nogpu" -DCMAKE_BUILD_TYPE=Release -DDACVOX_BUILD_GPU=OFF -DDACVOX_BUILD_BENCH=OFF

echo "== ThreadSanitizer (gcc): the CPU renderer's threads"
# The tests that render and bench on several threads, built with -fsanitize=thread; any report
# fails them. Skipped, saying so, where TSan itself cannot run (some kernels' address layouts).
mkdir -p "$ROOT/build"
if printf 'int main(void) { return 0; }\n' | gcc -x c -fsanitize=thread -o "$ROOT/build/tsan-probe" - &&
   "$ROOT/build/tsan-probe"; then
  ONLY="test_cli_render test_cli_bench test_render_rect test_traverse_api" TEST_ENV="TSAN_OPTIONS=halt_on_error=1" \
    run_suite "$ROOT/build/ci-tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS=-fsanitize=thread \
    -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DDACVOX_BUILD_BENCH=OFF
else
  echo "ThreadSanitizer cannot run on this machine: skipped"
fi

echo "== fuzz smoke (clang: libFuzzer + ASan + UBSan, fixed seed)"
# Builds the library and the four fuzz targets with clang, which the suites above (gcc) do not
# (a clang-only link failure, libdacvox/traverse_shared.h's DVT_CPU_CLONES, once went unseen),
# then 2000 runs a target from the committed seeds, seed 1; a new finding fails the command
# (tools/fuzz.sh exits 1).
FUZZ_JOBS="$JOBS" FUZZ_ARGS="-seed=1 -runs=2000" "$ROOT/tools/fuzz.sh" all 120
