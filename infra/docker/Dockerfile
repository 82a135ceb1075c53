# Worker image for Ray clusters (head and workers) and the MLflow server of infra/mlflow: Ray 2.61 on CUDA,
# the BooSTer package with its workflows and every dependency baked in, so jobs need no `runtime_env: pip:`
# (that would copy the base env per job).
#   docker build -f infra/docker/Dockerfile -t ghcr.io/booster-stereo/booster:0.1.0 .
# The build context is the repository root; .dockerignore keeps .venv/, runs/ and .git/ out of it.
FROM rayproject/ray:2.61.0-py311-gpu

USER root
RUN apt-get update && apt-get install -y --no-install-recommends libgl1 libglib2.0-0 && rm -rf /var/lib/apt/lists/*
USER ray
WORKDIR /home/ray/booster

# dependencies first (a cached layer that only changes with pyproject.toml / the constraints): torch is the
# version the tests ran (constraints/tested.txt) in its CUDA build (PyPI's Linux x86_64 torch wheel is the
# CUDA one), then the package's own dependency list and extras installed from pyproject.toml against an
# empty package: fast (numba), sd (diffusers), server (mlflow[auth], psycopg2, boto3 for infra/mlflow), gcs
# (google-cloud-storage, for gs:// outputs and commits).
COPY --chown=ray:users pyproject.toml setup.py README.md ./
COPY --chown=ray:users constraints ./constraints
RUN pip install --no-cache-dir -c constraints/tested.txt "torch==2.13.0" && \
    mkdir -p booster workflows && touch booster/__init__.py workflows/__init__.py && \
    pip install --no-cache-dir -c constraints/tested.txt ".[server,sd,fast,gcs]" "ray[data,train,default]==2.61.0" && \
    pip uninstall -y booster && rm -rf booster workflows build *.egg-info

# the package, its workflows (workflows/*.yaml, shipped as the data package booster.workflows) included
COPY --chown=ray:users booster ./booster
COPY --chown=ray:users workflows ./workflows
RUN pip install --no-cache-dir --no-deps . && booster --version && cd /tmp && \
    python -c "from booster.workflow.packaged import packaged_workflows as p; assert 'demo' in p(), p()"

ENV MLFLOW_DISABLE_TELEMETRY=true \
    RAY_USAGE_STATS_ENABLED=0 \
    HF_HOME=/home/ray/.cache/huggingface
