#!/usr/bin/env bash
# test_glsl_vulkan: glsl/dacvox.glsl inside the CLI's render shader compiles to Vulkan SPIR-V
# (glslangValidator, vulkan1.1, the buffer through the DACVOX_BUFFER accessor macro) for our
# blob, SVDAG32 and the thesis DAC, and for every specialisation (5 leaf kinds x DAC levels 1, 2,
# 8 x unique children 0/1), the stack depth (our blob at 1 and 20 inner levels, the baselines at
# 1), the checked mode (alone and specialised), shared-memory levels, the node in registers and
# the stack in shared memory (generic, specialised, the baselines). The GL tests compile through
# Mesa; this is the Vulkan engines' path.
#   tests/glsl_vulkan.sh OUTDIR
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: glsl_vulkan.sh OUTDIR}
rm -rf "$out"
specs=(checked=DACVOX_BOUNDS_CHECK shared=DACVOX_SHARED_LEVELS regs=DVT_NODE_IN_REGISTERS
       checked_spec=DACVOX_BOUNDS_CHECK,DACVOX_LEAF_KIND=3,DACVOX_DAC_LEVELS=2,DACVOX_UNIQUE_CHILDREN=1
       regs_spec=DVT_NODE_IN_REGISTERS,DACVOX_LEAF_KIND=3,DACVOX_DAC_LEVELS=1,DACVOX_UNIQUE_CHILDREN=0
       regs_spec6=DVT_NODE_IN_REGISTERS,DACVOX_LEAF_KIND=3,DACVOX_DAC_LEVELS=2,DACVOX_UNIQUE_CHILDREN=1,DACVOX_INNER_LEVELS=6
       shared_spec=DACVOX_SHARED_LEVELS,DACVOX_LEAF_KIND=3,DACVOX_DAC_LEVELS=1,DACVOX_UNIQUE_CHILDREN=1,DACVOX_INNER_LEVELS=6
       stack=DACVOX_SHARED_STACK stack_sv=DACVOX_SHARED_STACK,DACVOX_SVDAG32 stack_th=DACVOX_SHARED_STACK,DACVOX_THESIS
       stack_spec=DACVOX_SHARED_STACK,DACVOX_LEAF_KIND=3,DACVOX_DAC_LEVELS=1,DACVOX_UNIQUE_CHILDREN=1,DACVOX_INNER_LEVELS=6
       stack_spec_nu=DACVOX_SHARED_STACK,DACVOX_LEAF_KIND=1,DACVOX_DAC_LEVELS=2,DACVOX_UNIQUE_CHILDREN=0,DACVOX_INNER_LEVELS=4
       depth1=DACVOX_LEAF_KIND=1,DACVOX_DAC_LEVELS=1,DACVOX_UNIQUE_CHILDREN=0,DACVOX_INNER_LEVELS=1
       depth20=DACVOX_BOUNDS_CHECK,DACVOX_LEAF_KIND=4,DACVOX_DAC_LEVELS=8,DACVOX_UNIQUE_CHILDREN=1,DACVOX_INNER_LEVELS=20
       svdag32_depth=DACVOX_SVDAG32,DACVOX_INNER_LEVELS=1 thesis_depth=DACVOX_THESIS,DACVOX_INNER_LEVELS=1)
for k in 0 1 2 3 4; do
  for d in 1 2 8; do
    for u in 0 1; do specs+=("k${k}_d${d}_u${u}=DACVOX_LEAF_KIND=$k,DACVOX_DAC_LEVELS=$d,DACVOX_UNIQUE_CHILDREN=$u"); done
  done
done
"$root/bench/vk_shader_stats.sh" "$out" "${specs[@]}" >/dev/null
n=$(ls "$out"/*.spv | wc -l)
want=$((3 + ${#specs[@]}))
# each file a SPIR-V module: magic 0x07230203, little-endian
for f in "$out"/*.spv; do
  [ "$(od -An -tx4 -N4 "$f" | tr -d ' ')" = 07230203 ] || { echo "glsl_vulkan: $f is not SPIR-V" >&2; exit 1; }
done
[ "$n" -eq "$want" ] || { echo "glsl_vulkan: $n SPIR-V modules, expected $want" >&2; exit 1; }
echo "glsl_vulkan: $n SPIR-V modules (ours, svdag32, thesis, ${#specs[@]} switch sets)"
