#!/usr/bin/env bash
# Proves the package works for a consumer: cmake --install, then find_package, pkg-config,
# and add_subdirectory builds of a small program that must run and print the right count.
set -euo pipefail
BUILD_DIR="$1"; SOURCE_DIR="$2"; WORK="$3"
rm -rf "$WORK"; mkdir -p "$WORK"
cmake --install "$BUILD_DIR" --prefix "$WORK/prefix" >/dev/null

cmake -S "$SOURCE_DIR/tests/package" -B "$WORK/fp" -DCMAKE_PREFIX_PATH="$WORK/prefix" >/dev/null
cmake --build "$WORK/fp" >/dev/null
"$WORK/fp/consumer"

PKG_CONFIG_PATH="$(dirname "$(find "$WORK/prefix" -name dacvox.pc | head -1)")"
export PKG_CONFIG_PATH
cc -std=c99 -o "$WORK/pc_consumer" "$SOURCE_DIR/tests/package/consumer.c" $(pkg-config --cflags --libs dacvox)
"$WORK/pc_consumer"

cmake -S "$SOURCE_DIR/tests/package" -B "$WORK/sub" -DDACVOX_SOURCE_DIR="$SOURCE_DIR" >/dev/null
cmake --build "$WORK/sub" >/dev/null
"$WORK/sub/consumer"
echo "package: find_package, pkg-config and add_subdirectory consumers ok"
