#!/usr/bin/env bash
# Proves the package works for a consumer: cmake --install, then find_package, pkg-config,
# and add_subdirectory (shared library) builds of a small program that must run and print the
# right count; the shared library exports dacvox_* alone.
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
LD_LIBRARY_PATH="$(dirname "$PKG_CONFIG_PATH")${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$WORK/pc_consumer" # a shared install

# add_subdirectory, built as a shared library: the consumer runs against it, and the library
# exports the public API alone (libdacvox/dacvox.map)
cmake -S "$SOURCE_DIR/tests/package" -B "$WORK/sub" -DDACVOX_SOURCE_DIR="$SOURCE_DIR" -DBUILD_SHARED_LIBS=ON >/dev/null
cmake --build "$WORK/sub" >/dev/null
"$WORK/sub/consumer"
so=$(find "$WORK/sub" -name 'libdacvox.so.*.*' | head -1)
[ -n "$so" ] || { echo "package: no shared libdacvox in $WORK/sub" >&2; exit 1; }
exported=$(nm -D --defined-only "$so" | awk '{print $NF}')
others=$(printf '%s\n' "$exported" | grep -v '^dacvox_' || true)
[ -z "$others" ] || { echo "package: $so exports more than dacvox_*:" >&2; printf '%s\n' "$others" >&2; exit 1; }
echo "package: find_package, pkg-config and add_subdirectory (shared, $(printf '%s\n' "$exported" | wc -l) dacvox_* symbols) consumers ok"
