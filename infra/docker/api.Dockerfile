# SPDX-License-Identifier: GPL-3.0-or-later
# The job service without Blender: the HTTP API (`matfarm serve --no-runner`), the runner
# (`matfarm runner`, the Ray driver) and the Ray head node (infra/k8s/raycluster.yaml runs the
# runner beside the head). Build from the repository root:
#   docker build -f infra/docker/api.Dockerfile -t matfarm-api .
FROM python:3.11-slim-bookworm

ARG RAY_VERSION=2.61.0
ARG TORCH_INDEX=https://download.pytorch.org/whl/cpu

# wget for KubeRay's health probes of the head; no Blender libraries: renders run elsewhere.
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends wget \
 && rm -rf /var/lib/apt/lists/*

RUN useradd --create-home --uid 1000 --shell /bin/bash matfarm \
 && mkdir -p /data && chown matfarm:matfarm /data
ENV VIRTUAL_ENV=/opt/venv PATH=/opt/venv/bin:$PATH PYTHONUNBUFFERED=1
RUN python -m venv /opt/venv \
 && echo 'export PATH=/opt/venv/bin:$PATH' > /etc/profile.d/matfarm-venv.sh

WORKDIR /src
COPY . /src
# Every requirement of matfarm except bpy, then matfarm itself.
RUN pip install --no-cache-dir --upgrade pip \
 && python infra/docker/requirements.py --without bpy > /tmp/requirements.txt \
 && pip install --no-cache-dir --extra-index-url "$TORCH_INDEX" -r /tmp/requirements.txt \
      "ray[default]==${RAY_VERSION}" \
 && pip install --no-cache-dir --no-deps /src \
 && rm -rf /src /tmp/requirements.txt

USER matfarm
WORKDIR /home/matfarm
ENV MATFARM_DATA_DIR=/data RAY_worker_niceness=0
EXPOSE 8000
CMD ["matfarm", "serve", "--host", "0.0.0.0", "--port", "8000", "--no-runner"]
