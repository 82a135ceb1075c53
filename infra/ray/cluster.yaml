# Ray cluster launcher (AWS example; swap `provider` for GCP/Azure/on-prem). `ray up infra/ray/cluster.yaml`
# Worker groups: gpu-generate (Depth Anything + SD inpainting actors), gpu-train (Ray Train), cpu-warp
# (forward warping, ingest, SGBM). Custom resources route workflow stages (see workflows/zero_shot.yaml).
cluster_name: booster

max_workers: 40
upscaling_speed: 1.0
idle_timeout_minutes: 10

docker:
  image: ghcr.io/booster-stereo/booster:0.1.0
  container_name: booster
  pull_before_run: true
  run_options: ["--ulimit nofile=65536:65536", "--shm-size=16g", "-v /data:/data:ro", "-v /mnt/shared:/mnt/shared"]

provider:
  type: aws
  region: us-west-2
  cache_stopped_nodes: false

auth:
  ssh_user: ubuntu

available_node_types:
  head:
    node_config:
      InstanceType: m6i.2xlarge
      ImageId: latest_dlami
    resources: {"CPU": 4}
    min_workers: 0
    max_workers: 0

  gpu-generate:
    node_config:
      InstanceType: g5.2xlarge          # 1x A10G
      ImageId: latest_dlami
    resources: {"CPU": 8, "GPU": 1, "gpu_generate": 1}
    min_workers: 0
    max_workers: 8

  gpu-train:
    node_config:
      InstanceType: p4d.24xlarge        # 8x A100
      ImageId: latest_dlami
    resources: {"CPU": 96, "GPU": 8, "gpu_train": 1}
    min_workers: 0
    max_workers: 1

  cpu-warp:
    node_config:
      InstanceType: c6i.8xlarge
      ImageId: latest_dlami
    resources: {"CPU": 32, "cpu_warp": 1}
    min_workers: 0
    max_workers: 16

head_node_type: head

# Ray 2.61 refuses to start without an auth token: generate one on your machine once
# (`ray get-auth-token --generate`, it writes ~/.ray/auth_token); `ray up` copies it to every node.
file_mounts:
  "~/.ray/auth_token": "~/.ray/auth_token"
# The shared filesystem (datasets at /data, workflow outputs at /mnt/shared) is mounted on the host, before
# the container starts (initialization_commands run outside docker); docker.run_options bind it into the
# container. EFS example; replace <fs-id>. Every node must mount the same filesystem (see infra/README.md).
initialization_commands:
  - sudo mkdir -p /data /mnt/shared
  - mountpoint -q /mnt/shared || sudo mount -t efs <fs-id>:/ /mnt/shared
setup_commands: []
head_setup_commands: []
worker_setup_commands: []

# the dashboard / job server listens on the head's loopback only, port 8265; `ray dashboard infra/ray/cluster.yaml`
# forwards it to http://127.0.0.1:8265 on your machine (the RAY_ADDRESS infra/README.md submits to)
head_start_ray_commands:
  - ray stop
  - >-
    ray start --head --port=6379 --dashboard-host=127.0.0.1 --dashboard-port=8265 --object-manager-port=8076
    --autoscaling-config=~/ray_bootstrap_config.yaml --num-cpus=4
worker_start_ray_commands:
  - ray stop
  - ray start --address=$RAY_HEAD_IP:6379 --object-manager-port=8076
