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

# The simulation layer, when the build has it: the installed steady-sim runs an installed
# scenario (model and scenarios are data under share/steady), and a project finds steady::sim.
sim_targets=$(find "$tmp/prefix" -name steadySimTargets.cmake -print -quit)
if [[ -n $sim_targets ]]; then
  scenario=$tmp/prefix/share/steady/scenarios/paper-velocity-stop.yaml
  test -f "$tmp/prefix/share/steady/models/rx60.xml"
  test -f "$tmp/prefix/include/steady/sim/simulation.hpp"
  "$tmp/prefix/bin/steady-sim" run "$scenario" --out "$tmp/sim-run" --no-figures >"$tmp/sim.log" \
    || { cat "$tmp/sim.log"; exit 1; }
  test -s "$tmp/sim-run/log.csv"
  cmake -S "$here/sim" -B "$tmp/build-sim" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
    -DCMAKE_BUILD_TYPE=Release >"$tmp/configure-sim.log" || { cat "$tmp/configure-sim.log"; exit 1; }
  cmake --build "$tmp/build-sim" -j2 >"$tmp/build-sim.log" || { cat "$tmp/build-sim.log"; exit 1; }
  "$tmp/build-sim/consumer_sim" "$scenario"
  echo "consumer: steady-sim, its data and find_package(steady COMPONENTS sim) work from an install"
fi

# The Python package, when the build has it (-DSTEADY_BUILD_PYTHON=ON): imported from the prefix
# alone (the source and build trees out of reach), it plans a motion.
py_pkg=$(find "$tmp/prefix" -path '*dist-packages/steady/__init__.py' -print -quit)
if [[ -n $py_pkg ]]; then
  (cd "$tmp" && PYTHONPATH=$(dirname "$(dirname "$py_pkg")") /usr/bin/python3 -c '
import steady.otg as otg
traj = otg.calculate(otg.InputParameters(current_position=[0.0], target_position=[1.0],
                                         max_velocity=[1.0], max_acceleration=[1.0],
                                         max_jerk=[1.0]), 0.001)
assert otg.__file__.startswith("'"$tmp"'/prefix"), otg.__file__
print("consumer: the installed Python package plans a motion of %.6f s" % traj.duration)')
fi
