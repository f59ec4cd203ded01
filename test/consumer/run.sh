#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then builds and runs the
# consumer project against it: find_package(ctopprm) must work as documented.
set -euo pipefail
build_dir=$1
source_dir=$2
scenes_dir=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > /dev/null
cmake -S "$source_dir" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$work/build" -j2 > /dev/null
LD_LIBRARY_PATH="$work/prefix/lib:${LD_LIBRARY_PATH:-}" "$work/build/consumer"
LD_LIBRARY_PATH="$work/prefix/lib:${LD_LIBRARY_PATH:-}" "$work/build/scene_consumer" "$scenes_dir/poles.yaml"
