#!/usr/bin/env bash
# Compiles the GLSL sources that DACVOX_GPU_SPIRV_DIR collected (tools/gpu/gpu_spirv.c: one
# DIR/KEY.comp per program a run made) into OpenGL SPIR-V, DIR/KEY.spv, which later runs with
# the same DACVOX_GPU_SPIRV_DIR load instead of compiling GLSL:
#   DACVOX_GPU_SPIRV_DIR=DIR dacvox bench ... --gpu   # on any GL: writes DIR/KEY.comp
#   bench/gl_spirv.sh DIR                              # here: DIR/KEY.spv
#   DACVOX_GPU_SPIRV_DIR=DIR dacvox bench ... --gpu   # the same programs, from SPIR-V
# --aml gives the default block's uniforms locations, which gpu_spirv.c reads back by name.
set -euo pipefail
dir=${1:?usage: gl_spirv.sh DIR}
n=0
for c in "$dir"/*.comp; do
  [ -e "$c" ] || continue
  s=${c%.comp}.spv
  [ -e "$s" ] && continue
  glslangValidator -G --aml -S comp -o "$s.tmp" "$c" >"${c%.comp}.log" || { cat "${c%.comp}.log" >&2; rm -f "$s.tmp"; exit 1; }
  mv "$s.tmp" "$s"; rm -f "${c%.comp}.log"; n=$((n+1))
done
echo "gl_spirv: $n new module(s) in $dir"
