#!/usr/bin/env bash
# Installs the build tree into a temporary prefix and checks the package a consumer gets:
# - the files are installed; the exported target asks for C++20 and passes on no compile
#   option, and the config finds only what a consumer links (yaml-cpp), not nlohmann_json;
# - tests/install_consumer, built with find_package(scriptmotion), no standard of its own and
#   -Wall ... -Werror (in the installed headers too), with each of several sets of flags
#   (plain; -O3 -march=native -ffp-contract=fast; the same with clang++ when there is one),
#   prints for every example spec, by Motion::at, Motion::sample and the CSV writer, the very
#   bytes of `eval --samples N --columns <all>`.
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
package="$work/prefix/lib/cmake/scriptmotion"
grep -q 'INTERFACE_COMPILE_FEATURES "cxx_std_20"' "$package/scriptmotionTargets.cmake" ||
    { echo "the exported target does not ask for cxx_std_20"; exit 1; }
if grep -n 'INTERFACE_COMPILE_OPTIONS' "$package"/*.cmake; then echo "the exported target passes compile options on"; exit 1; fi
if grep -n -i 'nlohmann' "$package"/*.cmake; then echo "the package names nlohmann_json, which consumers never see"; exit 1; fi

grep -qw fma /proc/cpuinfo 2>/dev/null ||
    echo "note: this CPU has no FMA, so the builds with contraction cannot show a difference here"
cli="$work/prefix/bin/scriptmotion"
columns=t,px,py,pz,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,wx,wy,wz,alphax,alphay,alphaz,s,u,speed
samples=61
for spec in "$source"/specs/examples/*.yaml; do
    "$cli" eval "$spec" --samples "$samples" --columns "$columns" > "$work/$(basename "$spec" .yaml).csv"
done

# consumer_variant NAME COMPILER FLAGS: builds the consumer and compares its output with eval's.
consumer_variant() {
    local name="$1" compiler="$2" flags="$3" dir="$work/consumer-$1"
    cmake -S "$source/tests/install_consumer" -B "$dir" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
          -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
    cmake --build "$dir" >/dev/null || { cmake --build "$dir" 2>&1 | tail -30; echo "consumer ($name) does not build"; exit 1; }
    if grep -q -- '-ffp-contract=off' "$dir/compile_commands.json"; then echo "consumer ($name) got -ffp-contract=off"; exit 1; fi
    local count=0
    for spec in "$source"/specs/examples/*.yaml; do
        local ref="$work/$(basename "$spec" .yaml).csv"
        for route in at sample writer; do
            "$dir/consumer" "$spec" "$samples" "$route" > "$work/out.csv" 2> "$work/err.txt"
            cmp -s "$work/out.csv" "$ref" || {
                echo "consumer ($name, $flags) by $route differs from eval on $(basename "$spec"):"
                diff "$ref" "$work/out.csv" | head -6
                exit 1
            }
            count=$((count + 1))
        done
    done
    echo "install consumer ($name: $compiler $flags): $count outputs byte-identical to eval's"
}
consumer_variant plain "${CXX:-c++}" ""
consumer_variant native "${CXX:-c++}" "-O3 -march=native -ffp-contract=fast"
if clang="$(command -v clang++ || command -v clang++-14)"; then
    consumer_variant clang "$clang" "-O3 -march=native -ffp-contract=fast"
fi
