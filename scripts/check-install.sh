#!/usr/bin/env bash
# Installs a built qmp into a temporary prefix, builds examples/cpp against
# the installed CMake package (find_package(qmp), qmp::qmp), runs it on the
# default example, and imports the installed Python module if it was built.
#
#   scripts/check-install.sh [BUILD_DIR]    (default: build)
#
# Exit code 0 when the example solved the problem; the prefix is removed.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
prefix="$(mktemp -d "${TMPDIR:-/tmp}/qmp-install.XXXXXX")"
trap 'rm -rf "$prefix"' EXIT

cmake --install "$build" --prefix "$prefix/usr" > "$prefix/install.log"
config=$(find "$prefix/usr" -name qmpConfig.cmake | head -n 1)
if [ -z "$config" ]; then echo "check-install: no qmpConfig.cmake installed" >&2; exit 1; fi
test -x "$prefix/usr/bin/qmp"
"$prefix/usr/bin/qmp" --version

launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
generator=()
if command -v ninja > /dev/null; then generator=(-G Ninja); fi
cmake -S "$root/examples/cpp" -B "$prefix/example" "${generator[@]}" "${launcher[@]}" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix/usr" > "$prefix/configure.log"
cmake --build "$prefix/example" > "$prefix/build.log" || { cat "$prefix/build.log"; exit 1; }
# The installed headers compile cleanly with -Wall -Wextra.
if grep -q "warning:" "$prefix/build.log"; then cat "$prefix/build.log"; exit 1; fi
"$prefix/example/plan_example" "$root/examples/double_l.yaml"

module=$(find "$prefix/usr/lib/python3/dist-packages" -name 'qmp*.so' 2> /dev/null | head -n 1)
if [ -n "$module" ]; then
  (cd "$prefix" && PYTHONPATH="$(dirname "$module")" /usr/bin/python3 -c \
    "import qmp; print('python module', qmp.__version__, qmp.__file__)")
fi
echo "check-install: passed"
