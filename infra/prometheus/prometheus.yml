# SPDX-License-Identifier: GPL-3.0-or-later
# Prometheus scrape configuration for matfarm on Kubernetes (namespace matfarm, RayCluster
# matfarm). Mount an operator token (`matfarm token create --role operator --name prometheus`)
# at the credentials_file path below; the Ray jobs need RBAC to list pods in the namespace.
global:
  scrape_interval: 15s
  evaluation_interval: 15s

scrape_configs:
  # The job service: queue depth, jobs by state, workers, utilisation, render latency,
  # candidates and renders. Every API replica reports the same numbers (they come from
  # Redis), so scrape the Service, not each pod.
  - job_name: matfarm-api
    metrics_path: /metrics
    authorization:
      type: Bearer
      credentials_file: /etc/prometheus/secrets/matfarm-prometheus-token/token
    static_configs:
      - targets: [matfarm-api.matfarm.svc:8000]

  # Ray's per-node metrics agents (ray start --metrics-export-port=8080, port "metrics").
  - job_name: ray
    kubernetes_sd_configs:
      - role: pod
        namespaces:
          names: [matfarm]
    relabel_configs:
      - source_labels: [__meta_kubernetes_pod_label_ray_io_cluster]
        regex: matfarm
        action: keep
      - source_labels: [__meta_kubernetes_pod_container_port_name]
        regex: metrics
        action: keep
      - source_labels: [__meta_kubernetes_pod_label_ray_io_group]
        target_label: ray_group
      - source_labels: [__meta_kubernetes_pod_name]
        target_label: pod
