#!/usr/bin/env bash
# Set up matfarm and run a real job on the bundled example image (a render of a library
# material at other parameters, made by scripts/make_example_image.py), on an embedded local
# Ray with one Blender worker per core. A few minutes on a 2-core machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=${1:-out/quickstart}
.venv/bin/matfarm run examples/images/brick_variant.jpg --n 8 --k 4 --mcmc-iters 16 \
    --out "$out"
echo
echo "results are in $out/ (best.py, best.blend, best.jpg, result.json, candidates/)"
