# SPDX-License-Identifier: GPL-3.0-or-later
# The HTTP API and web UI (`matfarm serve --no-runner`); the runner runs beside the Ray head
# (raycluster.yaml). Stateless apart from Redis and the shared /data volume, so it scales out.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: matfarm-api
  labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: api}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: api}
  template:
    metadata:
      labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: api}
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 1000
        runAsGroup: 1000
        fsGroup: 1000
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: api
          image: matfarm/api:0.1.0
          command: [matfarm, serve, --host, 0.0.0.0, --port, "8000", --no-runner]
          env:
            - name: REDIS_PASSWORD
              valueFrom:
                secretKeyRef: {name: matfarm-redis, key: password}
            - name: MATFARM_REDIS_URL
              value: redis://:$(REDIS_PASSWORD)@matfarm-redis:6379/0
            - name: MATFARM_DATA_DIR
              value: /data
            - name: MATFARM_MODELS_DIR
              value: /models
          ports:
            - name: http
              containerPort: 8000
          readinessProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 10
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            initialDelaySeconds: 20
            periodSeconds: 20
          resources:
            requests: {cpu: 500m, memory: 1Gi}
            limits: {memory: 2Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
            - {name: models, mountPath: /models, readOnly: true}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: matfarm-data}
        - name: models
          persistentVolumeClaim: {claimName: matfarm-models, readOnly: true}
---
apiVersion: v1
kind: Service
metadata:
  name: matfarm-api
  labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: api}
spec:
  selector: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: api}
  ports:
    - name: http
      port: 8000
      targetPort: http
