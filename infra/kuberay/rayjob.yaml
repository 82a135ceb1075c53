# KubeRay RayJob: runs the Table 3 workflow on its own RayCluster (same groups as raycluster.yaml) and
# tears it down afterwards. The image already holds the code and workflows/ (runtimeEnv working_dir points
# at it); the tracking URI and credentials come from the Secret `booster-mlflow`.
#   kubectl apply -f infra/kuberay/rayjob.yaml
apiVersion: ray.io/v1
kind: RayJob
metadata:
  name: booster-zero-shot
  labels:
    app: booster
spec:
  entrypoint: booster workflow run workflows/zero_shot.yaml --set data_root=/data
  runtimeEnvYAML: "# `ray job submit --working-dir . --runtime-env infra/ray/runtime_env.yaml -- booster workflow run ...`\n\
    # Ships the code and workflow files of the working dir; dependencies come from the image (no `pip:`).\nworking_dir: \"\
    /home/ray/booster\"\nexcludes:\n  - \".git\"\n  - \".venv\"\n  - \"runs\"\n  - \"benchmarks/out\"\n  - \"**/__pycache__\"\
    \n  - \"*.safetensors\"\n  - \"*.parquet\"\nenv_vars:\n  MLFLOW_DISABLE_TELEMETRY: \"true\"\n  RAY_USAGE_STATS_ENABLED:\
    \ \"0\"\n  TOKENIZERS_PARALLELISM: \"false\"\n  # MLFLOW_TRACKING_URI is taken from the cluster nodes' environment (set\
    \ from the booster-mlflow secret /\n  # the launcher's worker env), never written here.\n"
  shutdownAfterJobFinishes: true
  ttlSecondsAfterFinished: 3600
  submissionMode: K8sJobMode
  rayClusterSpec:
    rayVersion: 2.61.0
    enableInTreeAutoscaling: true
    headGroupSpec:
      rayStartParams:
        dashboard-host: 127.0.0.1
        num-cpus: '4'
      template:
        spec:
          containers:
          - name: ray-head
            image: ghcr.io/booster-stereo/booster:0.1.0
            resources:
              limits:
                cpu: '4'
                memory: 16Gi
              requests:
                cpu: '4'
                memory: 16Gi
            envFrom:
            - secretRef:
                name: booster-mlflow
            ports:
            - containerPort: 6379
              name: gcs
            - containerPort: 8265
              name: dashboard
            - containerPort: 10001
              name: client
    workerGroupSpecs:
    - groupName: gpu-generate
      replicas: 0
      minReplicas: 0
      maxReplicas: 8
      rayStartParams:
        num-gpus: '1'
        resources: '"{\"gpu_generate\": 1}"'
      template:
        spec:
          containers:
          - name: ray-worker
            image: ghcr.io/booster-stereo/booster:0.1.0
            resources:
              limits:
                cpu: '8'
                memory: 32Gi
                nvidia.com/gpu: 1
              requests:
                cpu: '8'
                memory: 32Gi
                nvidia.com/gpu: 1
            envFrom:
            - secretRef:
                name: booster-mlflow
    - groupName: gpu-train
      replicas: 0
      minReplicas: 0
      maxReplicas: 1
      rayStartParams:
        num-gpus: '8'
        resources: '"{\"gpu_train\": 1}"'
      template:
        spec:
          containers:
          - name: ray-worker
            image: ghcr.io/booster-stereo/booster:0.1.0
            resources:
              limits:
                cpu: '64'
                memory: 512Gi
                nvidia.com/gpu: 8
              requests:
                cpu: '64'
                memory: 512Gi
                nvidia.com/gpu: 8
            envFrom:
            - secretRef:
                name: booster-mlflow
            volumeMounts:
            - name: dshm
              mountPath: /dev/shm
          volumes:
          - name: dshm
            emptyDir:
              medium: Memory
              sizeLimit: 64Gi
    - groupName: cpu-warp
      replicas: 1
      minReplicas: 0
      maxReplicas: 16
      rayStartParams:
        resources: '"{\"cpu_warp\": 1}"'
      template:
        spec:
          containers:
          - name: ray-worker
            image: ghcr.io/booster-stereo/booster:0.1.0
            resources:
              limits:
                cpu: '32'
                memory: 64Gi
              requests:
                cpu: '32'
                memory: 64Gi
            envFrom:
            - secretRef:
                name: booster-mlflow
