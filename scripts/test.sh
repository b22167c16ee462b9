#!/usr/bin/env bash
# Builds and runs the whole test suite: the CI preset (optimised, with assertions), the same
# tests under AddressSanitizer and UndefinedBehaviorSanitizer, and a program that finds the
# installed library with find_package(speculum). Installs missing Debian packages first.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh

cmake --workflow --preset ci

# Tests that load the GL driver turn leak checking off themselves (tests/CMakeLists.txt).
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cmake --workflow --preset ci-sanitize

# The file loaders under libFuzzer (docs/fuzzing.md): the checked-in corpus, then 40 s a target.
SPECULUM_FUZZ_SECONDS=${SPECULUM_FUZZ_SECONDS:-40} ./scripts/fuzz.sh

# The library as an embedding program sees it: install, then build examples/embed against it.
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install build/ci --prefix "$prefix" >/dev/null
cmake -S examples/embed -B "$prefix/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$prefix/build" >/dev/null
LD_LIBRARY_PATH="$prefix/lib:${LD_LIBRARY_PATH:-}" "$prefix/build/embed_example" "$prefix/embed.png"
echo "embed example: ok"

# The installed program runs from its prefix, and from a copy of it elsewhere: it finds
# libspeculum through its RUNPATH ($ORIGIN/../lib), not through LD_LIBRARY_PATH.
moved=$(mktemp -d)
trap 'rm -rf "$prefix" "$moved"' EXIT
cp -a "$prefix/." "$moved/"
for bin in "$prefix/bin/speculum" "$moved/bin/speculum"; do
  env -u LD_LIBRARY_PATH "$bin" --version
  env -u LD_LIBRARY_PATH "$bin" render --size 32x18 -o "$moved/installed.png" 2>/dev/null
done
echo "installed speculum: ok"

# The same against a static install (the library target alone built and installed): the package
# config finds every dependency the static library brings, and the program needs no libspeculum.so.
cmake --workflow --preset static
static_prefix=$(mktemp -d)
trap 'rm -rf "$prefix" "$moved" "$static_prefix"' EXIT
cmake --install build/static --prefix "$static_prefix" --component library >/dev/null
cmake -S examples/embed -B "$static_prefix/build" -G Ninja -DCMAKE_PREFIX_PATH="$static_prefix" >/dev/null
cmake --build "$static_prefix/build" >/dev/null
if readelf -d "$static_prefix/build/embed_example" | grep -q 'libspeculum'; then
  echo "embed example (static): linked against a shared libspeculum" >&2
  exit 1
fi
"$static_prefix/build/embed_example" "$static_prefix/embed.png"
echo "embed example (static): ok"
