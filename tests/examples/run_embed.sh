#!/usr/bin/env bash
# The embed examples against the installed package: cmake --install, then examples/embed built
# with find_package(dacvox) (C and C++), and embed.c built with pkg-config alone. All three
# must run and print the same line; with a .dacvox file the blob size they print must be the
# file's size (stat), and the C and C++ builds must agree on it too.
set -euo pipefail
BUILD_DIR="$1"; SOURCE_DIR="$2"; WORK="$3"
rm -rf "$WORK"; mkdir -p "$WORK"
cmake --install "$BUILD_DIR" --prefix "$WORK/prefix" >/dev/null
test -f "$WORK/prefix/include/dacvox/dacvox.hpp"

cmake -S "$SOURCE_DIR/examples/embed" -B "$WORK/fp" -DCMAKE_PREFIX_PATH="$WORK/prefix" >/dev/null
cmake --build "$WORK/fp" >/dev/null
c_line="$("$WORK/fp/embed_c")"
cpp_line="$("$WORK/fp/embed_cpp")"

PKG_CONFIG_PATH="$(dirname "$(find "$WORK/prefix" -name dacvox.pc | head -1)")"
export PKG_CONFIG_PATH
glsldir="$(pkg-config --variable=glsldir dacvox)"
cc -std=c99 -DDACVOX_GLSL_DIR="\"$glsldir\"" -o "$WORK/pc_embed" "$SOURCE_DIR/examples/embed/embed.c" \
  $(pkg-config --cflags --libs dacvox)
pc_line="$("$WORK/pc_embed")"

echo "C:          $c_line"
echo "C++:        $cpp_line"
echo "pkg-config: $pc_line"
[ "$c_line" = "$cpp_line" ] && [ "$c_line" = "$pc_line" ]
case "$c_line" in *"include ok"*) ;; *) exit 1 ;; esac
# A picking ray straight down onto a ball of 32 cells lands on its top, inside the box.
case "$c_line" in *"pick (0, 0, 0) colour 0"*) echo "the picking ray missed" >&2; exit 1 ;; esac

# With a file: sizes and counts against the file itself, for the .dacvox and the .vox paths.
if [ -f "$SOURCE_DIR/tests/data/blob/colour_tiny.dacvox" ]; then
  f="$SOURCE_DIR/tests/data/blob/colour_tiny.dacvox"
  line="$("$WORK/fp/embed_cpp" "$f")"
  echo "C++ $f: $line"
  case "$line" in "blob $(stat -c %s "$f") bytes"*) ;; *) echo "blob size differs from the file's" >&2; exit 1 ;; esac
  [ "$line" = "$("$WORK/fp/embed_c" "$f")" ]
fi
echo "embed: find_package (C, C++) and pkg-config builds ok"
