#!/bin/sh
# The traversal's C copy under CUDA (bench/cuda_trace.cu), for what GL cannot give: register
# and local-memory use per kernel (cuobjdump) and Nsight Compute's counters. On a machine with
# nvcc (the device tool), from the repo root, on the files bench/cuda_trace_prep wrote to DIR:
#   bench/cuda_trace.sh DIR            build, then time ours and SVDAG32 in turns
#   NCU=1 bench/cuda_trace.sh DIR      also Nsight Compute's sections for one frame of each
set -e
dir=${1:?usage: cuda_trace.sh DIR}
here=$(cd "$(dirname "$0")" && pwd)
b=$dir/build
mkdir -p "$b"
arch=${ARCH:-sm_90}
# NVFLAGS: more nvcc options for the kernels (e.g. --fmad=false: no contraction into FMAs, as GLSL precise)
nvcc -O3 -arch=$arch -lineinfo $NVFLAGS -c $(cat "$dir/ours.defines") -DCT_NAME=ours "$here/cuda_trace_kernel.cu" -o "$b/ours.o"
nvcc -O3 -arch=$arch -lineinfo $NVFLAGS -c -DDACVOX_SVDAG32 $(cat "$dir/svdag32.defines") -DCT_NAME=svdag32 \
  "$here/cuda_trace_kernel.cu" -o "$b/svdag32.o"
nvcc -O3 -arch=$arch "$here/cuda_trace.cu" "$b/ours.o" "$b/svdag32.o" -o "$b/cuda_trace"
cuobjdump -res-usage "$b/cuda_trace" | grep -A1 "Function ct_trace" | sed 's/^ *//'
"$b/cuda_trace" "$dir"
if [ "${NCU:-0}" = 1 ]; then
  # after the warm-up pass (2 launches per frame), frame 0 of each structure
  frames=$(cut -d' ' -f3 "$dir/info.txt")
  ncu -k regex:ct_trace_ --launch-skip $((2 * frames)) --launch-count 2 --section SpeedOfLight \
    --section Occupancy --section LaunchStats --section WarpStateStats --section SchedulerStats \
    --section InstructionStats --section MemoryWorkloadAnalysis "$b/cuda_trace" "$dir" 1
fi
