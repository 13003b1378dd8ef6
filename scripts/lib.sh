# Shared by the scripts in scripts/: installs what a fresh Debian 12 machine lacks and builds.
# Source it; do not run it.

SCRIPTMOTION_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SCRIPTMOTION_BUILD="${SCRIPTMOTION_BUILD:-$SCRIPTMOTION_ROOT/build}"
# Debian packages the build and the tests need.
SCRIPTMOTION_DEBS="cmake ninja-build g++ libcli11-dev nlohmann-json3-dev libyaml-cpp-dev doctest-dev python3-venv python3-dev groff-base time libxml2-utils librsvg2-bin pkg-config libbullet-dev"

as_root() {
    if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi
}

# Installs the Debian packages that are missing (apt-get as root, sudo otherwise).
install_debs() {
    local missing=""
    for pkg in "$@"; do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing="$missing $pkg"
    done
    if [ -n "$missing" ]; then
        echo "scripts: installing Debian packages:$missing" >&2
        as_root apt-get update -q >/dev/null
        # shellcheck disable=SC2086
        DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -q $missing >/dev/null
    fi
}

# Configures and builds into $SCRIPTMOTION_BUILD.
build_project() {
    install_debs $SCRIPTMOTION_DEBS
    cmake -S "$SCRIPTMOTION_ROOT" -B "$SCRIPTMOTION_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
    cmake --build "$SCRIPTMOTION_BUILD" -j "$(nproc)"
}

# A Python virtual environment with the pinned packages of scripts/requirements.txt.
python_env() {
    local venv="$SCRIPTMOTION_ROOT/.venv"
    if [ ! -x "$venv/bin/python" ] || ! cmp -s "$SCRIPTMOTION_ROOT/scripts/requirements.txt" "$venv/requirements.txt"; then
        python3 -m venv "$venv"
        "$venv/bin/pip" install -q --disable-pip-version-check -r "$SCRIPTMOTION_ROOT/scripts/requirements.txt"
        cp "$SCRIPTMOTION_ROOT/scripts/requirements.txt" "$venv/requirements.txt"
    fi
    SCRIPTMOTION_PYTHON="$venv/bin/python"
}

# `pip install .` of the Python module into a virtual environment under the build folder (its
# CMake build kept there too, so a second run is quick), with the physics engines of the
# examples under examples/ (scripts/requirements-engines.txt), then its tests against the CLI
# built in $SCRIPTMOTION_BUILD.
python_module_test() {
    local venv="$SCRIPTMOTION_BUILD/python-venv"
    [ -x "$venv/bin/python" ] || python3 -m venv "$venv"
    "$venv/bin/pip" install -q --disable-pip-version-check -r "$SCRIPTMOTION_ROOT/scripts/requirements-python.txt" \
        -r "$SCRIPTMOTION_ROOT/scripts/requirements-engines.txt" -r "$SCRIPTMOTION_ROOT/scripts/requirements-distributed.txt"
    local wheels="$SCRIPTMOTION_BUILD/python-wheels"
    rm -rf "$wheels"
    # `pip wheel .` then `pip install .`, both on the same CMake build folder (the second build is
    # then a no-op); the tests check the wheel's name and version.
    CMAKE_BUILD_PARALLEL_LEVEL="$(nproc)" "$venv/bin/pip" wheel -q --disable-pip-version-check --no-deps \
        --config-settings=build-dir="$SCRIPTMOTION_BUILD/python-wheel" -w "$wheels" "$SCRIPTMOTION_ROOT"
    CMAKE_BUILD_PARALLEL_LEVEL="$(nproc)" "$venv/bin/pip" install -q --disable-pip-version-check \
        --config-settings=build-dir="$SCRIPTMOTION_BUILD/python-wheel" "$SCRIPTMOTION_ROOT"
    (cd "$SCRIPTMOTION_ROOT/tests/python" &&
        SCRIPTMOTION_CLI="$SCRIPTMOTION_BUILD/scriptmotion" SCRIPTMOTION_WHEELS="$wheels" SCRIPTMOTION_REQUIRE_ENGINES=1 \
        "$venv/bin/python" -m pytest -q "$@")
}
