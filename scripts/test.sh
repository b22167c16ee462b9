#!/usr/bin/env bash
# Builds and runs the whole test suite: the CI preset (optimised, with assertions), the same
# tests under AddressSanitizer and UndefinedBehaviorSanitizer, and a program that finds the
# installed library with find_package(speculum). Installs missing Debian packages first.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh

cmake --workflow --preset ci

# Mesa's own allocations outlive the process on purpose; see tests/lsan.supp.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cmake --workflow --preset ci-sanitize

# The library as an embedding program sees it: install, then build examples/embed against it.
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install build/ci --prefix "$prefix" >/dev/null
cmake -S examples/embed -B "$prefix/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$prefix/build" >/dev/null
LD_LIBRARY_PATH="$prefix/lib:${LD_LIBRARY_PATH:-}" "$prefix/build/embed_example" "$prefix/embed.png"
echo "embed example: ok"
