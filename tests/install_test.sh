#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, builds tests/install_consumer against it
# with find_package(scriptmotion), runs it, and compares its positions with `eval`.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1" source="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
for f in bin/scriptmotion include/scriptmotion/scriptmotion.hpp include/scriptmotion/version.hpp \
         share/man/man1/scriptmotion.1 share/man/man5/scriptmotion-spec.5 \
         share/bash-completion/completions/scriptmotion lib/cmake/scriptmotion/scriptmotion-config.cmake \
         lib/cmake/scriptmotion/scriptmotion-config-version.cmake; do
    [ -e "$work/prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
cmake -S "$source/tests/install_consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
spec="$source/specs/examples/03_advanced_constant_speed.yaml"
"$work/consumer/consumer" "$spec" 12 > "$work/loop.txt"
[ "$(wc -l < "$work/loop.txt")" = 13 ] || { echo "consumer printed $(wc -l < "$work/loop.txt") lines, expected 13"; exit 1; }
# The same states through the installed command line.
times="$(cut -d' ' -f1 "$work/loop.txt" | paste -sd,)"
"$work/prefix/bin/scriptmotion" eval "$spec" --at "$times" --columns t,px,py,pz,vx,vy,vz | tail -n +2 | tr ',' ' ' > "$work/eval.txt"
python3 - "$work/loop.txt" "$work/eval.txt" <<'PY'
import sys
a = [list(map(float, l.split())) for l in open(sys.argv[1])]
b = [list(map(float, l.split())) for l in open(sys.argv[2])]
assert len(a) == len(b) == 13, (len(a), len(b))
worst = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb))
assert worst == 0, f"consumer and eval differ by {worst}"
print("install consumer: 13 states identical to eval's")
PY
