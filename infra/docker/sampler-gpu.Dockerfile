# SPDX-License-Identifier: GPL-3.0-or-later
# Sampler node: a Ray node with an NVIDIA GPU that runs vLLM sampler replicas (the `vllm` extra
# of pyproject.toml). No Blender. Build from the repository root:
#   docker build -f infra/docker/sampler-gpu.Dockerfile -t matfarm-sampler-gpu .
# torch's CUDA 13 wheels bring their own CUDA libraries; the node needs an NVIDIA driver that
# supports CUDA 13 and the NVIDIA container runtime. With plain Docker:
#   docker run --gpus 1 -e HEAD_ADDRESS=head:6379 IMAGE sampler
ARG CUDA_IMAGE=nvidia/cuda:13.0.1-runtime-ubuntu22.04
FROM ${CUDA_IMAGE}

ARG PYTHON_VERSION=3.11
ARG RAY_VERSION=2.61.0
# The newest vLLM whose torch pin (torch==2.13.0) matches pyproject.toml's.
ARG VLLM_VERSION=0.32.0

# Python 3.11 from Ubuntu (every matfarm image runs the same minor version as the Ray head);
# the headers and a C compiler for Triton's run-time launcher builds; wget for KubeRay's probes.
RUN apt-get update \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      python${PYTHON_VERSION} python${PYTHON_VERSION}-venv python${PYTHON_VERSION}-dev \
      gcc libc6-dev wget ca-certificates \
 && rm -rf /var/lib/apt/lists/*

RUN useradd --create-home --uid 1000 --shell /bin/bash matfarm
ENV VIRTUAL_ENV=/opt/venv PATH=/opt/venv/bin:$PATH PYTHONUNBUFFERED=1
RUN python${PYTHON_VERSION} -m venv /opt/venv \
 && echo 'export PATH=/opt/venv/bin:$PATH' > /etc/profile.d/matfarm-venv.sh

WORKDIR /src
COPY . /src
# Every requirement of matfarm and its vllm extra except bpy (never loaded here), then matfarm.
RUN pip install --no-cache-dir --upgrade pip \
 && python infra/docker/requirements.py --extra vllm --without bpy > /tmp/requirements.txt \
 && pip install --no-cache-dir -r /tmp/requirements.txt \
      "ray[default]==${RAY_VERSION}" "vllm==${VLLM_VERSION}" \
 && pip install --no-cache-dir --no-deps /src \
 && install -m 0755 infra/docker/ray-node.sh /usr/local/bin/matfarm-ray-node \
 && rm -rf /src /tmp/requirements.txt

USER matfarm
WORKDIR /home/matfarm
ENV RAY_worker_niceness=0
ENTRYPOINT ["/usr/local/bin/matfarm-ray-node"]
CMD ["sampler"]
