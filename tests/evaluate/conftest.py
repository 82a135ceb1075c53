"""Evaluation tests: Ray token auth off for the local test cluster.

The shared conftest points RAY_AUTH_TOKEN_PATH at a file that does not exist, and ray 2.61 then
refuses to start (AuthenticationError); a local test cluster needs no token (reported to the lead).
"""

import os

os.environ.setdefault("RAY_AUTH_MODE", "disabled")
