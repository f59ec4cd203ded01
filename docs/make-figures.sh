#!/usr/bin/env bash
# Regenerates the pictures of README.md and docs/algorithm.md with the
# command line: bash docs/make-figures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${1:-build}/ctopprm
out=docs/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
draw() {  # name scene layers [extra arguments]
  local name=$1 scene=$2 layers=$3
  shift 3
  "$cli" plan "scenes/$scene.yaml" --seed 1 --layers "$layers" --svg "$tmp/$name.svg" "$@" > /dev/null
  rsvg-convert -w 900 "$tmp/$name.svg" -o "$out/$name.png"
}
draw windows-1-3-1 windows-1-3-1 paths
draw stage-roadmap windows-1-3-1 roadmap
draw stage-clusters windows-1-3-1 clusters
draw stage-cluster-graph windows-1-3-1 clusters,graph
draw stage-paths windows-1-3-1 clusters,graph,paths
draw building building paths
draw poles poles paths
