#!/usr/bin/env bash
# Builds the CLI's GPU render shader (tools/cli/cli_render_gpu.c's main, glsl/dacvox.glsl) as
# Vulkan SPIR-V for bench/vk_shader_stats.c, one file per structure and per switch set:
#   bench/vk_shader_stats.sh OUTDIR [NAME=DEFINE[,DEFINE...]]...
# writes OUTDIR/ours.spv, svdag32.spv, thesis.spv and OUTDIR/NAME.spv (our blob with those
# #defines, each NAME or NAME=VALUE). VK_GROUP="W H" sets the work group (default "8 4", the
# CLI's). Needs glslangValidator and python3.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: vk_shader_stats.sh OUTDIR [NAME=DEFINE,...]...}
shift
mkdir -p "$out"
read -r gw gh <<<"${VK_GROUP:-8 4}"
# The render shader's main, from its C string literal.
python3 - "$root/tools/cli/cli_render_gpu.c" >"$out/main.glsl" <<'PY'
import ast, re, sys
src = open(sys.argv[1]).read()
body = src.split("SHADER_MAIN =", 1)[1].split(";\n", 1)[0]
print("".join(ast.literal_eval(s) for s in re.findall(r'"(?:[^"\\]|\\.)*"', body)), end="")
PY
build() { # NAME "DEFINES-TEXT"
  {
    printf '#version 450\nlayout(local_size_x = %u, local_size_y = %u) in;\n' "$gw" "$gh"
    cat <<'HEAD'
layout(std430, set = 0, binding = 0) readonly buffer Scene { uint words[]; } scene;
layout(std430, set = 0, binding = 1) writeonly buffer Image { uint pixels[]; };
layout(std430, set = 0, binding = 2) readonly buffer Palette { uint palette[]; };
layout(std140, set = 0, binding = 3) uniform Params {
    vec3 u_origin; vec3 u_dir00; vec3 u_du; vec3 u_dv; uint u_width; uint u_height;
    vec3 u_light; float u_ambient; uint u_background; uint u_shadows;
};
#define DACVOX_BUFFER scene.words
HEAD
    printf '%b' "$2"
    cat "$root/glsl/dacvox.glsl" "$out/main.glsl"
  } >"$out/$1.comp"
  glslangValidator -S comp -V --target-env vulkan1.1 -o "$out/$1.spv" "$out/$1.comp" >"$out/$1.log" ||
    { cat "$out/$1.log" >&2; exit 1; }
}
build ours ""
build svdag32 "#define DACVOX_SVDAG32 1\n"
build thesis "#define DACVOX_THESIS 1\n"
for spec in "$@"; do
  name=${spec%%=*}
  defs=""
  IFS=, read -ra list <<<"${spec#*=}"
  for d in "${list[@]}"; do defs+="#define ${d%%=*} $( [[ $d == *=* ]] && echo "${d#*=}" || echo 1)\n"; done
  build "$name" "$defs"
done
ls "$out"/*.spv
