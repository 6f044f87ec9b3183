#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Join an existing Ray cluster as a matfarm node, outside KubeRay (KubeRay replaces the image's
# command with its own `ray start`, see infra/k8s/raycluster.yaml):
#   docker run -e HEAD_ADDRESS=head:6379 [-e RENDER_SLOTS=1 -e SCORER_SLOTS=1] IMAGE render
#   docker run --gpus 1 -e HEAD_ADDRESS=head:6379 [-e SAMPLER_GPUS=1] IMAGE sampler
# The resource names come from matfarm.cluster.resources, so they cannot drift.
set -euo pipefail
role=${1:-render}
[ $# -gt 0 ] && shift
: "${HEAD_ADDRESS:?set HEAD_ADDRESS=host:port of the Ray head (GCS, usually :6379)}"
# Ray starts workers at nice 15; matfarm's render workers are the work (cluster/connect.py).
export RAY_worker_niceness=${RAY_worker_niceness:-0}

resources=$(ROLE=$role python - <<'PY'
import json
import os

from matfarm.cluster.resources import BLENDER_SLOT, SAMPLER_GPU, SCORER_SLOT

role = os.environ["ROLE"]
if role == "render":
    res = {BLENDER_SLOT: int(os.environ.get("RENDER_SLOTS", "1")),
           SCORER_SLOT: int(os.environ.get("SCORER_SLOTS", "1"))}
elif role == "sampler":
    res = {SAMPLER_GPU: int(os.environ.get("SAMPLER_GPUS", "1"))}
else:
    raise SystemExit(f"ray-node.sh: unknown role {role!r} (render or sampler)")
print(json.dumps(res))
PY
)

extra=()
[ "$role" = sampler ] && extra+=(--num-gpus="${SAMPLER_GPUS:-1}")
exec ray start --address="$HEAD_ADDRESS" --resources="$resources" \
  --metrics-export-port=8080 --block "${extra[@]}" "$@"
