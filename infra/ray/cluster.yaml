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

file_mounts: {}
initialization_commands: []
# mount the shared filesystem for datasets and workflow outputs on every node (EFS example; see README):
#   sudo mkdir -p /data /mnt/shared && sudo mount -t efs <fs-id>:/ /mnt/shared
setup_commands: []
head_# mount the shared filesystem for datasets and workflow outputs on every node (EFS example; see README):
#   sudo mkdir -p /data /mnt/shared && sudo mount -t efs <fs-id>:/ /mnt/shared
setup_commands: []
worker_# mount the shared filesystem for datasets and workflow outputs on every node (EFS example; see README):
#   sudo mkdir -p /data /mnt/shared && sudo mount -t efs <fs-id>:/ /mnt/shared
setup_commands: []

# the dashboard / job server listens on the head's loopback only; reach it with `ray dashboard cluster.yaml`
head_start_ray_commands:
  - ray stop
  - >-
    ray start --head --port=6379 --dashboard-host=127.0.0.1 --object-manager-port=8076
    --autoscaling-config=~/ray_bootstrap_config.yaml --num-cpus=4
worker_start_ray_commands:
  - ray stop
  - ray start --address=$RAY_HEAD_IP:6379 --object-manager-port=8076
