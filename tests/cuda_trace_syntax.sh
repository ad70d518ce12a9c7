#!/usr/bin/env bash
# test_cuda_trace_syntax: bench/cuda_trace_kernel.cu (glsl/dacvox.glsl's C copy as a CUDA kernel)
# still compiles as C++ with the CUDA built-ins stubbed (tests/cuda_stub.h), for our blob generic
# and specialised and for SVDAG32, and so does its host side bench/cuda_trace.cu (the runtime's
# calls declared in tests/cuda_runtime_stub), so the device benchmark does not rot between card
# sessions.
#   tests/cuda_trace_syntax.sh CXX
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cxx=${1:?usage: cuda_trace_syntax.sh CXX}
sets=("-DCT_NAME=ours"
      "-DCT_NAME=ours -DDACVOX_LEAF_KIND=3 -DDACVOX_DAC_LEVELS=1 -DDACVOX_UNIQUE_CHILDREN=1 -DDACVOX_INNER_LEVELS=6"
      "-DCT_NAME=ours -DDACVOX_LEAF_KIND=1 -DDACVOX_DAC_LEVELS=3 -DDACVOX_UNIQUE_CHILDREN=0 -DDACVOX_INNER_LEVELS=9"
      "-DCT_NAME=svdag32 -DDACVOX_SVDAG32=1 -DDACVOX_INNER_LEVELS=5")
for s in "${sets[@]}"; do
  # shellcheck disable=SC2086
  "$cxx" -std=c++17 -fsyntax-only -Wall -Werror -Wno-unused-function -x c++ -include "$root/tests/cuda_stub.h" $s \
    "$root/bench/cuda_trace_kernel.cu"
done
# the host side, against the runtime calls declared in tests/cuda_runtime_stub
"$cxx" -std=c++17 -fsyntax-only -Wall -Werror -x c++ -I "$root/tests/cuda_runtime_stub" "$root/bench/cuda_trace.cu"
echo "cuda_trace_syntax: the kernel in ${#sets[@]} configurations and the host side compile as C++"
