# SPDX-License-Identifier: GPL-3.0-or-later
# kubectl apply -k infra/k8s   (after creating the Secret matfarm-redis: docs/deploy.md)
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: matfarm
resources:
  - namespace.yaml
  - storage.yaml
  - redis.yaml
  - api.yaml
  - raycluster.yaml
  - networkpolicy.yaml
labels:
  - pairs: {app.kubernetes.io/part-of: matfarm}
images:
  # Point these at your registry and the tag you built (docs/deploy.md).
  - name: matfarm/api
    newTag: 0.1.0
  - name: matfarm/render-worker
    newTag: 0.1.0
  - name: matfarm/sampler-gpu
    newTag: 0.1.0
