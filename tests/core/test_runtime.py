"""booster.runtime: the one digest, the dict helpers and the one place that starts Ray."""

from __future__ import annotations

import math

import pytest

from booster.runtime.dicts import deep_merge, flatten
from booster.runtime.digest import canonical_json, digest_json


def test_digest_is_sha256_of_canonical_json():
    # sha256("{}") is a published constant
    assert digest_json({}, None) == "44136fa355b3678a1146ad16f7e8649e94fb4fc21fe77e8310c060f61caaff8a"
    assert digest_json({"b": [1, 2], "a": 1}, 16, salt="X") == digest_json({"a": 1, "b": [1, 2]}, 16, salt="X")
    assert canonical_json({"b": 1, "a": {"d": 2, "c": 3}}) == '{"a":{"c":3,"d":2},"b":1}'
    assert digest_json({"a": 1}, 12) != digest_json({"a": 1}, 12, salt="Y")
    with pytest.raises(ValueError):
        canonical_json({"x": math.nan})


def test_deep_merge_both_meanings_of_an_empty_mapping_and_no_mutation():
    base = {"a": {"x": 1, "y": 2}, "r": {"custom": {"gpu": 1}}, "k": [1]}
    over = {"a": {"y": 3}, "r": {"custom": {}}, "n": 5}
    merged = deep_merge(base, over)
    assert merged == {"a": {"x": 1, "y": 3}, "r": {"custom": {"gpu": 1}}, "k": [1], "n": 5}
    cleared = deep_merge(base, over, empty_clears=True)
    assert cleared["r"] == {"custom": {}} and cleared["a"] == {"x": 1, "y": 3}
    merged["a"]["x"] = 99
    merged["k"].append(2)
    assert base == {"a": {"x": 1, "y": 2}, "r": {"custom": {"gpu": 1}}, "k": [1]}


def test_flatten_dotted_leaves():
    assert flatten({"a": {"b": 1, "c": {}}, "d": [1, 2]}) == {"a.b": 1, "a.c": {}, "d": [1, 2]}
    assert flatten({"x": {"y": None}}, "protocol.") == {"protocol.x.y": None}


@pytest.mark.timeout(120)
def test_ensure_ray_uses_an_initialised_ray(ray_session):
    from booster.runtime.ray_session import data_context, ensure_ray

    s = ensure_ray()
    assert not s.started and s.fixed
    import ray

    before = ray.data.DataContext.get_current().execution_options.preserve_order
    with data_context(preserve_order=not before) as ctx:
        assert ctx.execution_options.preserve_order is (not before)
    assert ray.data.DataContext.get_current().execution_options.preserve_order is before


def test_a_joining_driver_hands_its_storage_and_tracking_login_to_the_job_but_not_inside_a_submitted_job():
    from booster.runtime.ray_session import JOB_CONFIG_ENV, joined_runtime_env

    shell = {"AWS_ACCESS_KEY_ID": "k", "AWS_ENDPOINT_URL": "http://10.0.0.9:9000", "MLFLOW_TRACKING_PASSWORD": "pw",
             "MLFLOW_EXPERIMENT_NAME": "e", "HOME": "/h", "SECRET": "s"}
    # the cluster's nodes started with their own environment: every task of the joined job gets these
    assert joined_runtime_env(shell) == {"runtime_env": {"env_vars": {
        "AWS_ACCESS_KEY_ID": "k", "AWS_ENDPOINT_URL": "http://10.0.0.9:9000", "MLFLOW_TRACKING_PASSWORD": "pw"}}}
    # a submitted job's runtime env holds them already (booster submit), and Ray refuses the same key twice
    assert joined_runtime_env({**shell, JOB_CONFIG_ENV: "{}"}) == {}
    assert joined_runtime_env({"HOME": "/h"}) == {}  # nothing to hand on: Ray reuses idle workers


def test_a_gcs_jobs_workers_get_the_emulator_endpoint_and_project_but_not_a_local_key_file_path():
    from booster.runtime.remote_env import remote_env

    shell = {"STORAGE_EMULATOR_HOST": "http://10.0.0.9:9023", "GOOGLE_CLOUD_PROJECT": "p",
             "GOOGLE_APPLICATION_CREDENTIALS": "/home/me/key.json", "AWS_ACCESS_KEY_ID": "k", "HOME": "/h"}
    # a key file path names a file on this machine: a node without it would fail to load it instead of using its
    # own service account
    assert remote_env(shell) == {"STORAGE_EMULATOR_HOST": "http://10.0.0.9:9023", "GOOGLE_CLOUD_PROJECT": "p",
                                 "AWS_ACCESS_KEY_ID": "k"}
