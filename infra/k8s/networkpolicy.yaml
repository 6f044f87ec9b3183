# SPDX-License-Identifier: GPL-3.0-or-later
# What the render pods (Blender workers, CPU scorers) may reach: the other Ray pods of the
# cluster (GCS, raylets, object transfers: Ray picks ports, so all of them) and DNS. Not Redis,
# not the API, not the internet; and only the Ray pods and the metrics scrape may reach them.
# A program that escaped the Python policy and the Blender child's sandbox still finds no
# network beyond the Ray cluster, whose every call needs the Ray token (RAY_AUTH_MODE=token).
# Needs a network plugin that enforces NetworkPolicy (Calico, Cilium...).
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: matfarm-render
  labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: render}
spec:
  podSelector:
    matchLabels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: render}
  policyTypes: [Ingress, Egress]
  ingress:
    - from:
        - podSelector:
            matchLabels: {ray.io/cluster: matfarm}
    - ports:
        - {port: metrics, protocol: TCP}
  egress:
    - to:
        - podSelector:
            matchLabels: {ray.io/cluster: matfarm}
    - to:
        - namespaceSelector: {}
          podSelector:
            matchLabels: {k8s-app: kube-dns}
      ports:
        - {port: 53, protocol: UDP}
        - {port: 53, protocol: TCP}
