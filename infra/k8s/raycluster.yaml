# SPDX-License-Identifier: GPL-3.0-or-later
# The render farm on KubeRay (ray.io/v1, KubeRay >= 1.1): a head with the matfarm runner beside
# it, CPU render workers and GPU sampler nodes, scaled by Ray's autoscaler.
#
# Custom resources (names from cluster/resources.py; infra tests compare them):
#   matfarm_blender_slot  one persistent Blender render worker (the actor also takes 1 CPU)
#   matfarm_scorer_slot   one scorer replica (torch on the CPU, 0 CPUs reserved)
#   matfarm_sampler_gpu   one GPU a sampler replica may use
# Every Ray container sets RAY_worker_niceness=0: Ray starts workers at nice 15, which starves
# the render workers whenever a scorer or the driver is busy (cluster/connect.py).
# The matfarm settings (MATFARM_*) are read by the runner and passed to the workers as settings
# objects, so only the runner and the API containers carry them.
apiVersion: ray.io/v1
kind: RayCluster
metadata:
  name: matfarm
  labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: ray}
spec:
  rayVersion: "2.61.0"
  enableInTreeAutoscaling: true
  autoscalerOptions:
    upscalingMode: Default
    # Blender workers are slow to start (bpy import, studio scene): keep idle nodes a while.
    idleTimeoutSeconds: 300
    imagePullPolicy: IfNotPresent
    resources:
      requests: {cpu: 250m, memory: 512Mi}
      limits: {cpu: 500m, memory: 512Mi}
    securityContext:
      runAsNonRoot: true
      runAsUser: 1000
  headGroupSpec:
    rayStartParams:
      # No work on the head: renders, scorers and samplers go to the worker groups.
      num-cpus: "0"
      dashboard-host: 0.0.0.0
      metrics-export-port: "8080"
    template:
      metadata:
        labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: ray-head}
      spec:
        securityContext:
          runAsNonRoot: true
          runAsUser: 1000
          runAsGroup: 1000
          fsGroup: 1000
          seccompProfile: {type: RuntimeDefault}
        containers:
          # The Ray container comes first (KubeRay's rule); the head runs the API image.
          - name: ray-head
            image: matfarm/api:0.1.0
            securityContext:
              allowPrivilegeEscalation: false
              capabilities: {drop: [ALL]}
            env:
              - {name: RAY_worker_niceness, value: "0"}
              # Ray token authentication (Ray >= 2.52): every Ray process of the cluster,
              # the runner included, presents the token from the Secret matfarm-ray-token.
              - {name: RAY_AUTH_MODE, value: token}
              - name: RAY_AUTH_TOKEN
                valueFrom:
                  secretKeyRef: {name: matfarm-ray-token, key: auth_token}
            ports:
              - {name: gcs, containerPort: 6379}
              - {name: dashboard, containerPort: 8265}
              - {name: client, containerPort: 10001}
              - {name: metrics, containerPort: 8080}
            resources:
              requests: {cpu: "2", memory: 8Gi}
              limits: {cpu: "2", memory: 8Gi}
            volumeMounts:
              - {name: ray-logs, mountPath: /tmp/ray}
              - {name: shared-mem, mountPath: /dev/shm}
          # The runner is a Ray driver: it needs a Ray node of its own (Ray Client, ray://,
          # cannot carry the samplers' streaming calls), so it shares the head's /tmp/ray.
          - name: runner
            image: matfarm/api:0.1.0
            securityContext:
              allowPrivilegeEscalation: false
              capabilities: {drop: [ALL]}
            command: [bash, -c]
            args:
              - |
                until ray health-check --address "$MATFARM_RAY_ADDRESS" >/dev/null 2>&1; do
                  sleep 2
                done
                # The runner looks for GPUs once, at start: wait for the sampler nodes.
                if [ "$WAIT_FOR_GPU" = 1 ]; then
                  until ray status --address "$MATFARM_RAY_ADDRESS" 2>/dev/null \
                      | grep -Eq '/[1-9][0-9.]* GPU'; do
                    sleep 5
                  done
                fi
                exec matfarm runner --workers "$RENDER_WORKERS" --max-jobs "$MAX_JOBS"
            env:
              - {name: RENDER_WORKERS, value: "8"}
              - {name: MAX_JOBS, value: "4"}
              - {name: WAIT_FOR_GPU, value: "1"}
              - {name: RAY_AUTH_MODE, value: token}
              - name: RAY_AUTH_TOKEN
                valueFrom:
                  secretKeyRef: {name: matfarm-ray-token, key: auth_token}
              # The render pods are themselves the sandbox (non-root, no capabilities, read-only
              # root, RuntimeDefault seccomp, NetworkPolicy matfarm-render); RuntimeDefault
              # forbids the user namespaces bubblewrap needs, so the Blender children run
              # "basic" (clean environment, rlimits). docs/sandbox.md: strict on Kubernetes.
              - {name: MATFARM_ISOLATION, value: basic}
              - name: MY_POD_IP
                valueFrom:
                  fieldRef: {fieldPath: status.podIP}
              - name: MATFARM_RAY_ADDRESS
                value: $(MY_POD_IP):6379
              - name: REDIS_PASSWORD
                valueFrom:
                  secretKeyRef: {name: matfarm-redis, key: password}
              - name: MATFARM_REDIS_URL
                value: redis://:$(REDIS_PASSWORD)@matfarm-redis:6379/0
              - {name: MATFARM_DATA_DIR, value: /data}
              - {name: MATFARM_CACHE_DIR, value: /data/cache}
              - {name: MATFARM_MODELS_DIR, value: /models}
              # Handed to the render workers: the interpreter path of the render image.
              - {name: MATFARM_WORKER_PYTHON, value: /opt/venv/bin/python}
              - {name: MATFARM_SAMPLER_REPLICAS, value: "1"}
              - {name: MATFARM_VLLM_TP, value: "1"}
              - {name: MATFARM_RECLAIM_MS, value: "30000"}
            resources:
              requests: {cpu: "2", memory: 4Gi}
              limits: {cpu: "2", memory: 4Gi}
            volumeMounts:
              - {name: ray-logs, mountPath: /tmp/ray}
              - {name: shared-mem, mountPath: /dev/shm}
              - {name: data, mountPath: /data}
              - {name: models, mountPath: /models, readOnly: true}
        volumes:
          - name: ray-logs
            emptyDir: {}
          - name: shared-mem
            emptyDir: {medium: Memory, sizeLimit: 2Gi}
          - name: data
            persistentVolumeClaim: {claimName: matfarm-data}
          - name: models
            persistentVolumeClaim: {claimName: matfarm-models, readOnly: true}
  workerGroupSpecs:
    # CPU render workers: one Blender slot per 4 cores (cluster/resources.py
    # THREADS_PER_WORKER) and one scorer slot per pod.
    - groupName: render
      replicas: 2
      minReplicas: 1
      maxReplicas: 32
      rayStartParams:
        num-cpus: "4"
        resources: '"{\"matfarm_blender_slot\": 1, \"matfarm_scorer_slot\": 1}"'
        metrics-export-port: "8080"
      template:
        metadata:
          labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: render}
        spec:
          securityContext:
            runAsNonRoot: true
            runAsUser: 1000
            runAsGroup: 1000
            fsGroup: 1000
            seccompProfile: {type: RuntimeDefault}
          containers:
            - name: ray-worker
              image: matfarm/render-worker:0.1.0
              securityContext:
                allowPrivilegeEscalation: false
                readOnlyRootFilesystem: true
                capabilities: {drop: [ALL]}
              env:
                - {name: RAY_worker_niceness, value: "0"}
                - {name: RAY_AUTH_MODE, value: token}
                - name: RAY_AUTH_TOKEN
                  valueFrom:
                    secretKeyRef: {name: matfarm-ray-token, key: auth_token}
              ports:
                - {name: metrics, containerPort: 8080}
              resources:
                # A Blender child is recycled past 1.5 GiB (MATFARM_RECYCLE_RSS_MB) and capped
                # at 8 GiB of address space; Ray's object store and a scorer need the rest.
                requests: {cpu: "4", memory: 8Gi}
                limits: {cpu: "4", memory: 8Gi}
              volumeMounts:
                - {name: shared-mem, mountPath: /dev/shm}
                # the only writable places of the read-only root: Ray's session and the
                # workers' private folders (/tmp), caches (the home folder)
                - {name: tmp, mountPath: /tmp}
                - {name: home, mountPath: /home/matfarm}
                # The scorers look for VGG19 in the torch hub cache (~/.cache/torch).
                - {name: models, mountPath: /home/matfarm/.cache/torch, subPath: torch,
                   readOnly: true}
          volumes:
            - name: shared-mem
              emptyDir: {medium: Memory, sizeLimit: 2Gi}
            - name: tmp
              emptyDir: {sizeLimit: 20Gi}
            - name: home
              emptyDir: {sizeLimit: 2Gi}
            - name: models
              persistentVolumeClaim: {claimName: matfarm-models, readOnly: true}
    # GPU sampler nodes (vLLM). At least one stays up: the runner refuses the vllm sampler
    # when the cluster has no GPU, so a scale-from-zero group would never be asked for.
    - groupName: sampler-gpu
      replicas: 1
      minReplicas: 1
      maxReplicas: 4
      rayStartParams:
        num-cpus: "8"
        num-gpus: "1"
        resources: '"{\"matfarm_sampler_gpu\": 1}"'
        metrics-export-port: "8080"
      template:
        metadata:
          labels: {app.kubernetes.io/name: matfarm, app.kubernetes.io/component: sampler}
        spec:
          securityContext:
            runAsNonRoot: true
            runAsUser: 1000
            runAsGroup: 1000
            fsGroup: 1000
            seccompProfile: {type: RuntimeDefault}
          tolerations:
            - {key: nvidia.com/gpu, operator: Exists, effect: NoSchedule}
          containers:
            - name: ray-worker
              image: matfarm/sampler-gpu:0.1.0
              securityContext:
                allowPrivilegeEscalation: false
                capabilities: {drop: [ALL]}
              env:
                - {name: RAY_worker_niceness, value: "0"}
                - {name: RAY_AUTH_MODE, value: token}
                - name: RAY_AUTH_TOKEN
                  valueFrom:
                    secretKeyRef: {name: matfarm-ray-token, key: auth_token}
              ports:
                - {name: metrics, containerPort: 8080}
              resources:
                requests: {cpu: "8", memory: 48Gi, nvidia.com/gpu: 1}
                limits: {cpu: "8", memory: 48Gi, nvidia.com/gpu: 1}
              volumeMounts:
                - {name: shared-mem, mountPath: /dev/shm}
                - {name: models, mountPath: /models, readOnly: true}
          volumes:
            - name: shared-mem
              emptyDir: {medium: Memory, sizeLimit: 16Gi}
            - name: models
              persistentVolumeClaim: {claimName: matfarm-models, readOnly: true}
