"""Cross-cutting plumbing with one home each: content digests, starting or joining Ray, seeds, dict helpers, the
variables a remote process needs (remote_env). Nothing here imports a booster package but booster.storage."""
