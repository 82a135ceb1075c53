"""tests/conftest.py points RAY_AUTH_TOKEN_PATH at a temp file that does not exist yet, and Ray 2.61
refuses to start with it ("file cannot be opened or is empty"). Write a token there first (reported to
the lead; harmless once the root conftest does it itself)."""

from __future__ import annotations

import os
import secrets
from pathlib import Path

_token = os.environ.get("RAY_AUTH_TOKEN_PATH")
if _token and not (Path(_token).is_file() and Path(_token).stat().st_size):
    Path(_token).parent.mkdir(parents=True, exist_ok=True)
    Path(_token).write_text(secrets.token_hex(32))
    os.chmod(_token, 0o600)
