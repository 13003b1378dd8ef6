#!/usr/bin/env bash
# The Bullet example as a test (ctest bullet_example): installs the build tree into a temporary
# prefix, builds examples/bullet against it with find_package(scriptmotion), runs it on
# examples 02 and 10 and checks that the box stays on the tray and that step velocities leave
# at most 1/5 of the slip Bullet's own inferred velocities leave in the same run. The specs are
# read from a folder whose name holds a quote, a backslash and a tab: the JSON's "spec" must
# still parse and give that path.
# Usage: test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1" source="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$source/examples/bullet" -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/example" >/dev/null || { cmake --build "$work/example" 2>&1 | tail -30; exit 1; }
specs="$work/say \"hi\" \\ to"$'\t'"tabs"
mkdir "$specs"
for spec in 02_simple_ease_in_out 10_follow_path_helix; do
    cp "$source/specs/examples/$spec.yaml" "$specs/"
    "$work/example/tray_box" "$specs/$spec.yaml" > "$work/out.json"
    cat "$work/out.json"
    python3 - "$work/out.json" "$specs/$spec.yaml" <<'PY'
import json, sys
result = json.load(open(sys.argv[1]))
assert result["spec"] == sys.argv[2], (result["spec"], sys.argv[2])
slip = result["max_slip_mm"]
assert result["on_tray"] == {"inferred": True, "exact": True, "step": True}, result["on_tray"]
assert slip["inferred"] > 0, slip
assert slip["step"] <= slip["inferred"] / 5, slip
assert slip["exact"] < slip["inferred"], slip
PY
done
