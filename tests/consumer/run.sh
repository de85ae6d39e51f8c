#!/usr/bin/env bash
# The install check: `cmake --install BUILD` into a temporary prefix, then this folder's project
# finds it with find_package(steady), builds against steady::otg and runs.
#
#   tests/consumer/run.sh [BUILD]      (default: build)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-build}" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log"
echo "consumer: installed $(grep -c Installing "$tmp/install.log") files into a temporary prefix"
cmake -S "$here" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release \
  >"$tmp/configure.log" || { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" -j2 >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
"$tmp/build/consumer"
if [[ -x $tmp/build/consumer_control ]]; then
  "$tmp/build/consumer_control"
fi
# The installed CLI runs from the prefix, and finds its installed plot script.
test -x "$tmp/prefix/bin/steady-otg"
test -f "$tmp/prefix/share/steady/plot_plan.py"
echo "consumer: find_package(steady) and steady::otg work from an install"
