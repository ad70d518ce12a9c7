#!/usr/bin/env bash
# test_radv_registers: what a real GPU register allocator makes of the include, without a GPU
# (bench/radv_shader_stats.sh: Mesa's RADV compiling for an AMD RDNA2 chip). Every shader
# compiles without spills; a stack sized for the scene (DACVOX_INNER_LEVELS) takes fewer vector
# registers than the 20-level default, for our blob and for SVDAG32; the blob-specialised shader
# fewer than the generic one; the unrolled two-level DAC reader no more than the plain array
# plus one allocation granule. Skips (77) where the RADV driver or the Vulkan headers are absent.
#   tests/radv_registers.sh OUTDIR
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: radv_registers.sh OUTDIR}
[ -f "/usr/share/vulkan/icd.d/radeon_icd.$(uname -m).json" ] || { echo "radv_registers: no RADV driver: skipped"; exit 77; }
[ -f /usr/include/vulkan/vulkan.h ] || { echo "radv_registers: no Vulkan headers: skipped"; exit 77; }
rm -rf "$out"
spec=DACVOX_LEAF_KIND=3,DACVOX_UNIQUE_CHILDREN=1
table=$("$root/bench/radv_shader_stats.sh" "$out" \
  blob_d20=$spec,DACVOX_DAC_LEVELS=1 blob_d6=$spec,DACVOX_DAC_LEVELS=1,DACVOX_INNER_LEVELS=6 \
  blob_d1=$spec,DACVOX_DAC_LEVELS=1,DACVOX_INNER_LEVELS=1 dac2_d1=$spec,DACVOX_DAC_LEVELS=2,DACVOX_INNER_LEVELS=1 \
  sv_d5=DACVOX_SVDAG32,DACVOX_INNER_LEVELS=5 2>/dev/null)
echo "$table"
get() { # SHADER COLUMN(2 VGPRs, 4 spilled)
  awk -v n="$1" -v c="$2" '$1 == n { print $c }' <<<"$table"
}
fail=0
check() { # CONDITION-TEXT A OP B
  if ! [ "$2" -"$3" "$4" ]; then echo "radv_registers: $1: $2 -$3 $4 is false" >&2; fail=1; fi
}
for s in ours svdag32 thesis blob_d20 blob_d6 blob_d1 dac2_d1 sv_d5; do
  v=$(get $s 2)
  [ -n "$v" ] || { echo "radv_registers: no figures for $s" >&2; exit 1; }
  check "$s spills" "$(get $s 4)" eq 0
done
check "our stack sized for 6 levels takes fewer VGPRs than 20" "$(get blob_d6 2)" lt "$(get blob_d20 2)"
check "SVDAG32's stack sized for 5 levels takes fewer VGPRs than 20" "$(get sv_d5 2)" lt "$(get svdag32 2)"
check "the blob-specialised shader takes fewer VGPRs than the generic one" "$(get blob_d20 2)" lt "$(get ours 2)"
check "the unrolled two-level DAC reader takes at most 8 VGPRs more than the plain array" \
  "$(get dac2_d1 2)" le "$(( $(get blob_d1 2) + 8 ))"
[ $fail = 0 ] && echo "radv_registers: ok"
exit $fail
