#!/usr/bin/env bash
# One command from a fresh Debian 12 machine (as root) to a picture: installs what is missing,
# builds the release preset, and renders the built-in default scene headless to speculum.png.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake --workflow --preset release
./build/release/speculum render -o speculum.png "$@"
