# SPDX-License-Identifier: GPL-3.0-or-later
# Shared volumes. matfarm-data holds MATFARM_DATA_DIR (job inputs and artifacts) and the
# runner's MATFARM_CACHE_DIR; the API pods and the runner (beside the Ray head) mount it at
# /data, so it needs ReadWriteMany (NFS, CephFS, EFS, Filestore...). matfarm-models holds the
# models the service may serve (MATFARM_MODELS_DIR=/models, one folder per model) and the
# VGG19 checkpoint under torch/hub/checkpoints/; the API, the runner, the sampler pods and the
# render pods (scorers) mount it read-only. Set storageClassName for your cluster.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: matfarm-data
  labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: data}
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 200Gi
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: matfarm-models
  labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: models}
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 200Gi
