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
  # HF_HOME on the shared filesystem: one Hugging Face cache (SD 2 inpainting, Depth Anything, DINOv2) for every
  # node instead of a download per container; HF_TOKEN reaches jobs through `booster submit` (runtime env)
  run_options: ["--ulimit nofile=65536:65536", "--shm-size=16g", "-v /data:/data:ro", "-v /mnt/shared:/mnt/shared",
                "-e HF_HOME=/mnt/shared/hf_home"]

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
      IamInstanceProfile: {Arn: "arn:aws:iam::<account-id>:instance-profile/booster-ray"}  # S3 without keys
    resources: {"CPU": 4}
    min_workers: 0
    max_workers: 0

  gpu-generate:
    node_config:
      InstanceType: g5.2xlarge          # 1x A10G
      ImageId: latest_dlami
      IamInstanceProfile: {Arn: "arn:aws:iam::<account-id>:instance-profile/booster-ray"}  # S3 without keys
    resources: {"CPU": 8, "GPU": 1, "gpu_generate": 1}
    min_workers: 0
    # zero_shot at paper scale: 8 Depth Anything + 8 SD actors (1 GPU each) in the generate stage, and the 4
    # pseudo-label actors of drivingstereo, which may run at the same time: 20 (booster workflow plan --cluster)
    max_workers: 20

  gpu-train:
    node_config:
      InstanceType: p4d.24xlarge        # 8x A100
      ImageId: latest_dlami
      IamInstanceProfile: {Arn: "arn:aws:iam::<account-id>:instance-profile/booster-ray"}  # S3 without keys
    resources: {"CPU": 96, "GPU": 8, "gpu_train": 1}
    min_workers: 0
    max_workers: 1

  cpu-warp:
    node_config:
      InstanceType: c6i.8xlarge
      ImageId: latest_dlami
      IamInstanceProfile: {Arn: "arn:aws:iam::<account-id>:instance-profile/booster-ray"}  # S3 without keys
    resources: {"CPU": 32, "cpu_warp": 1}
    min_workers: 0
    max_workers: 16

head_node_type: head

# Ray 2.61 refuses to start without an auth token: generate one on your machine once
# (`ray get-auth-token --generate`, it writes ~/.ray/auth_token); `ray up` copies it to every node.
file_mounts:
  "~/.ray/auth_token": "~/.ray/auth_token"
# Host mounts, before the container starts (initialization_commands run outside docker); docker.run_options
# bind them into the container. Every node mounts the same two (see infra/README.md):
#  * /data: the datasets bucket, read-only, with Mountpoint for Amazon S3 (credentials from the instance
#    profile); the dataset readers (ingest_source, evaluate) and the generators' single-view images folder can
#    also read the bucket directly with --set data_root=s3://<datasets-bucket>;
#  * /mnt/shared: EFS (replace <fs-id>), for the Hugging Face cache and, when outputs are not on S3, outputs.
initialization_commands:
  - sudo mkdir -p /data /mnt/shared
  - >-
    command -v mount-s3 || (wget -q -O /tmp/mount-s3.deb
    https://s3.amazonaws.com/mountpoint-s3-release/latest/x86_64/mount-s3.deb && sudo apt-get install -y /tmp/mount-s3.deb)
  - mountpoint -q /data || sudo mount-s3 --read-only --allow-other <datasets-bucket> /data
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
