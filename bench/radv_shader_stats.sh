#!/usr/bin/env bash
# Register and occupancy figures of the CLI's GPU render shader without a GPU: Mesa's RADV
# driver compiles for an AMD chip it is told to pretend is there (RADV_FORCE_FAMILY, its
# null winsys: nothing runs) and reports what its compiler (ACO) allocated, through
# bench/vk_shader_stats. Not an NVIDIA card's figures, but a real GPU register allocator's, where
# llvmpipe has none: on RDNA2 the per-ray stack arrays live in vector registers, so their depth
# and width show directly.
#   bench/radv_shader_stats.sh OUTDIR [NAME=DEFINE[,DEFINE...]]...
# builds OUTDIR/*.spv as bench/vk_shader_stats.sh does (ours, svdag32, thesis and each NAME) and
# prints one line per shader: VGPRs, SGPRs, spilled VGPRs, scratch bytes, waves per SIMD,
# instructions. FAMILY=navi21 (default) or another RADV family name (gfx90a, navi31, ...).
# Needs glslangValidator, a C compiler, Vulkan headers and mesa-vulkan-drivers.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: radv_shader_stats.sh OUTDIR [NAME=DEFINE,...]...}
shift
icd=/usr/share/vulkan/icd.d/radeon_icd.$(uname -m).json
[ -f "$icd" ] || { echo "radv_shader_stats: no RADV driver ($icd): apt-get install mesa-vulkan-drivers" >&2; exit 1; }
"$root/bench/vk_shader_stats.sh" "$out" "$@" >/dev/null
cc -std=c99 -O2 -Wall -o "$out/vk_shader_stats" "$root/bench/vk_shader_stats.c" -lvulkan
RADV_FORCE_FAMILY=${FAMILY:-navi21} VK_ICD_FILENAMES=$icd "$out/vk_shader_stats" "$out"/*.spv 2>"$out/stats.err" |
  awk -F'\t' '
    { n = $1; sub(/.*\//, "", n); sub(/\.spv$/, "", n); if (!(n in seen)) { seen[n] = 1; order[++count] = n } v[n, $2] = $3 }
    END {
      printf "%-16s %6s %6s %8s %8s %10s %7s\n", "shader", "VGPRs", "SGPRs", "spilled", "scratch", "waves/SIMD", "instr"
      for (i = 1; i <= count; i++) {
        n = order[i]
        printf "%-16s %6s %6s %8s %8s %10s %7s\n", n, v[n, "VGPRs"], v[n, "SGPRs"], v[n, "Spilled VGPRs"],
               v[n, "Scratch size"], v[n, "Subgroups per SIMD"], v[n, "Instructions"]
      }
    }'
grep -m1 "" "$out/stats.err" >&2 || true
