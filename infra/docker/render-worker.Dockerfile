# SPDX-License-Identifier: GPL-3.0-or-later
# Render worker: a Ray node that runs matfarm's headless Blender render workers (bpy from PyPI,
# Cycles on the CPU) and CPU scorers. Build from the repository root:
#   docker build -f infra/docker/render-worker.Dockerfile -t matfarm-render-worker .
# KubeRay replaces the command with its own `ray start` (infra/k8s/raycluster.yaml); with plain
# Docker the entry point joins a cluster: docker run -e HEAD_ADDRESS=head:6379 IMAGE render

# bpy 5.0.1 is built for CPython 3.11 only; bookworm matches the project's Debian 12 machines.
FROM python:3.11-slim-bookworm

ARG BPY_VERSION=5.0.1
ARG RAY_VERSION=2.61.0
# CPU build of torch (the scorers run on the CPU here); pyproject pins the version.
ARG TORCH_INDEX=https://download.pytorch.org/whl/cpu

# The libraries bpy loads at run time even headless (X/GL client libraries; the list in
# scripts/setup.sh), libxt6 for bpy's MaterialX hardware renderer, wget for KubeRay's
# health probes, and bubblewrap, the Blender children's sandbox (MATFARM_ISOLATION=strict).
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      libxrender1 libxi6 libxkbcommon0 libsm6 libxfixes3 libxxf86vm1 libegl1 libgl1 \
      libxt6 wget bubblewrap \
 && rm -rf /var/lib/apt/lists/*

RUN useradd --create-home --uid 1000 --shell /bin/bash matfarm
# The same interpreter path in every matfarm image: the runner hands its own
# (MATFARM_WORKER_PYTHON) to the render workers.
ENV VIRTUAL_ENV=/opt/venv PATH=/opt/venv/bin:$PATH PYTHONUNBUFFERED=1
# KubeRay runs `bash -lc`, and Debian's /etc/profile resets PATH for login shells.
RUN python -m venv /opt/venv \
 && echo 'export PATH=/opt/venv/bin:$PATH' > /etc/profile.d/matfarm-venv.sh

WORKDIR /src
COPY . /src
RUN pip install --no-cache-dir --upgrade pip \
 && pip install --no-cache-dir --extra-index-url "$TORCH_INDEX" \
      "bpy==${BPY_VERSION}" "ray[default]==${RAY_VERSION}" /src \
 && python -c "import bpy; print('bpy', bpy.app.version_string)" \
 && install -m 0755 infra/docker/ray-node.sh /usr/local/bin/matfarm-ray-node \
 && rm -rf /src

USER matfarm
WORKDIR /home/matfarm
# Ray starts workers at nice 15; matfarm's render workers are the work (cluster/connect.py).
ENV RAY_worker_niceness=0
ENTRYPOINT ["/usr/local/bin/matfarm-ray-node"]
CMD ["render"]
