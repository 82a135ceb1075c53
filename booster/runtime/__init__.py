"""Cross-cutting plumbing with one home each: content digests (more to come: starting or joining Ray, seeds,
dict helpers). Nothing here imports another booster package."""
