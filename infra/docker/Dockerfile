# Worker image for Ray clusters (head and workers): Ray 2.61 on CUDA, the BooSTer package and every
# dependency baked in, so jobs need no `runtime_env: pip:` (that would copy the base env per job).
#   docker build -f infra/docker/Dockerfile -t ghcr.io/booster-stereo/booster:0.1.0 .
FROM rayproject/ray:2.61.0-py311-gpu

USER root
RUN apt-get update && apt-get install -y --no-install-recommends libgl1 libglib2.0-0 && rm -rf /var/lib/apt/lists/*
USER ray
WORKDIR /home/ray/booster

# dependencies first (a cached layer that only changes with pyproject.toml): CUDA torch from the PyTorch
# index, then the package's own dependency list installed from pyproject.toml against an empty package,
# plus what the cluster needs beyond it (PostgreSQL / S3 clients for the MLflow server).
COPY --chown=ray:users pyproject.toml README.md ./
RUN pip install --no-cache-dir --index-url https://download.pytorch.org/whl/cu124 "torch>=2.3" && \
    mkdir -p booster && touch booster/__init__.py && \
    pip install --no-cache-dir . "ray[data,train,default]==2.61.0" "psycopg2-binary>=2.9" "boto3>=1.34" && \
    pip uninstall -y booster && rm -rf booster build *.egg-info

COPY --chown=ray:users booster ./booster
COPY --chown=ray:users workflows ./workflows
RUN pip install --no-cache-dir --no-deps . && booster --version

ENV MLFLOW_DISABLE_TELEMETRY=true \
    RAY_USAGE_STATS_ENABLED=0 \
    HF_HOME=/home/ray/.cache/huggingface
