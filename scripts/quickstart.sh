#!/usr/bin/env bash
# Set up matfarm and render the bundled example programs (Blender 3.3-style and current-API).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=${1:-out/quickstart}
.venv/bin/matfarm render examples/*.py --out "$out" --blend || true
echo
echo "renders and .blend files are in $out/"
