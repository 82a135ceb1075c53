# MLflow tracking server: PostgreSQL backend store + S3-compatible artifact store (MinIO), basic auth on.
#   cp infra/mlflow/mlflow.env.example infra/mlflow/mlflow.env   # fill in the secrets (file is git-ignored)
#   docker compose -f infra/mlflow/docker-compose.yaml --env-file infra/mlflow/mlflow.env up -d
# Every port is published on 127.0.0.1 only; put a TLS reverse proxy in front to serve other hosts.
# With an external S3 bucket, drop the minio services and set MLFLOW_S3_ENDPOINT_URL / the bucket URI.
name: booster-mlflow

services:
  postgres:
    image: postgres:16.4
    environment:
      POSTGRES_DB: mlflow
      POSTGRES_USER: ${POSTGRES_USER:?set POSTGRES_USER in mlflow.env}
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD in mlflow.env}
    volumes: [pgdata:/var/lib/postgresql/data]
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U $${POSTGRES_USER} -d mlflow"]
      interval: 5s
      retries: 20
    restart: unless-stopped

  minio:
    image: minio/minio:RELEASE.2025-04-22T22-12-26Z
    command: server /data --console-address :9001
    environment:
      MINIO_ROOT_USER: ${AWS_ACCESS_KEY_ID:?set AWS_ACCESS_KEY_ID in mlflow.env}
      MINIO_ROOT_PASSWORD: ${AWS_SECRET_ACCESS_KEY:?set AWS_SECRET_ACCESS_KEY in mlflow.env}
    volumes: [miniodata:/data]
    ports: ["127.0.0.1:9000:9000", "127.0.0.1:9001:9001"]
    restart: unless-stopped

  make-bucket:
    image: minio/mc:RELEASE.2025-04-16T18-13-26Z
    depends_on: [minio]
    environment:
      AWS_ACCESS_KEY_ID: ${AWS_ACCESS_KEY_ID}
      AWS_SECRET_ACCESS_KEY: ${AWS_SECRET_ACCESS_KEY}
      BUCKET: ${MLFLOW_BUCKET:-mlflow}
    entrypoint: ["/bin/sh", "-c", "until mc alias set s3 http://minio:9000 \"$$AWS_ACCESS_KEY_ID\" \"$$AWS_SECRET_ACCESS_KEY\"; do sleep 1; done; mc mb --ignore-existing s3/$$BUCKET"]

  mlflow:
    image: ghcr.io/booster-stereo/booster:0.1.0     # the worker image: booster[server] = mlflow[auth] + psycopg2 + boto3
    depends_on:
      postgres: {condition: service_healthy}
      make-bucket: {condition: service_completed_successfully}
    environment:
      MLFLOW_BACKEND_STORE_URI: postgresql://${POSTGRES_USER}:${POSTGRES_PASSWORD}@postgres:5432/mlflow
      MLFLOW_S3_ENDPOINT_URL: http://minio:9000
      AWS_ACCESS_KEY_ID: ${AWS_ACCESS_KEY_ID}
      AWS_SECRET_ACCESS_KEY: ${AWS_SECRET_ACCESS_KEY}
      MLFLOW_AUTH_CONFIG_PATH: /auth/basic_auth.ini
      MLFLOW_FLASK_SERVER_SECRET_KEY: ${MLFLOW_FLASK_SERVER_SECRET_KEY:?set MLFLOW_FLASK_SERVER_SECRET_KEY in mlflow.env}
      MLFLOW_TRACKING_USERNAME: admin
      MLFLOW_TRACKING_PASSWORD: ${MLFLOW_ADMIN_PASSWORD:?set MLFLOW_ADMIN_PASSWORD in mlflow.env}
      MLFLOW_SERVER_ENABLE_JOB_EXECUTION: "false"   # no job-runner workers (~1.6 GiB saved)
      MLFLOW_DISABLE_TELEMETRY: "true"
    # auth_cache_ttl_seconds: MLflow checks the password hash (scrypt) on every request unless it caches a good
    # login; measured here, about 0.3 s of server CPU per request, 81 s for a tiny two-node demo's 277 requests
    # (docs/notes/cluster.md). 60 s of cache: a changed password is honoured everywhere within a minute.
    command:
      - /bin/sh
      - -c
      - >-
        mkdir -p /auth && printf '[mlflow]\ndefault_permission = READ\ndatabase_uri = %s\nadmin_username = admin\nadmin_password = %s\nauth_cache_ttl_seconds = 60\n'
        "$$MLFLOW_BACKEND_STORE_URI" "$$MLFLOW_TRACKING_PASSWORD" > /auth/basic_auth.ini &&
        mlflow server --app-name basic-auth --host 0.0.0.0 --port 5000
        --backend-store-uri "$$MLFLOW_BACKEND_STORE_URI"
        --artifacts-destination s3://${MLFLOW_BUCKET:-mlflow}/artifacts --serve-artifacts
    ports: ["127.0.0.1:5000:5000"]
    restart: unless-stopped

volumes:
  pgdata: {}
  miniodata: {}
