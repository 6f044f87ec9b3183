# SPDX-License-Identifier: GPL-3.0-or-later
# Redis of the job service: jobs, queues (streams + consumer groups), progress, tokens.
# AOF persistence with every write synced (as the Redis `matfarm serve` starts locally), on a
# PersistentVolumeClaim. The password comes from the Secret matfarm-redis (key: password),
# created by hand (docs/deploy.md). redis 7.2 is the last BSD-licensed line.
apiVersion: v1
kind: Service
metadata:
  name: matfarm-redis
  labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: redis}
spec:
  clusterIP: None
  selector: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: redis}
  ports:
    - name: redis
      port: 6379
      targetPort: redis
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: matfarm-redis
  labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: redis}
spec:
  serviceName: matfarm-redis
  replicas: 1
  selector:
    matchLabels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: redis}
  template:
    metadata:
      labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: redis}
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 999
        runAsGroup: 999
        fsGroup: 999
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: redis
          image: redis:7.2.7-alpine
          args:
            - redis-server
            - --appendonly
            - "yes"
            - --appendfsync
            - always
            - --save
            - ""
            - --dir
            - /data
            - --requirepass
            - $(REDIS_PASSWORD)
          env:
            - name: REDIS_PASSWORD
              valueFrom:
                secretKeyRef: {name: matfarm-redis, key: password}
            - name: REDISCLI_AUTH
              valueFrom:
                secretKeyRef: {name: matfarm-redis, key: password}
          ports:
            - name: redis
              containerPort: 6379
          readinessProbe:
            exec:
              command: [redis-cli, ping]
            periodSeconds: 10
          livenessProbe:
            exec:
              command: [redis-cli, ping]
            initialDelaySeconds: 30
            periodSeconds: 20
          resources:
            requests: {cpu: 500m, memory: 1Gi}
            limits: {memory: 4Gi}
          volumeMounts:
            - name: redis-data
              mountPath: /data
  volumeClaimTemplates:
    - metadata:
        name: redis-data
      spec:
        accessModes: [ReadWriteOnce]
        resources:
          requests:
            storage: 20Gi
