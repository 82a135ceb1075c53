"""The GCS JSON-API emulator the tests run: ``gcp-storage-emulator``, in memory, on one loopback port, in its own
process — plus the one GCS rule BooSTer's commits rest on that the emulator does not implement.

``python tests/gcs_emulator.py PORT`` serves ``http://127.0.0.1:PORT``, prints ``ready`` once it listens, and
exits at once on SIGTERM. Nothing is written to disk.

Why a process of its own: with the emulator as a thread of the test process, pyarrow's ``open_input_file`` hung
until curl's 120 s timeout while the emulator thread sat idle, by all signs waiting for the GIL pyarrow held
(measured, 22 Dec).

What is added: object uploads honour ``ifGenerationMatch`` as GCS documents it — the upload proceeds only if the
live object's generation equals the value, ``0`` meaning "no live object", else ``412 Precondition Failed``.
gcp-storage-emulator 2026.7.19 ignores the parameter (a second upload with ``ifGenerationMatch=0`` replaces the
object: ``tests/storage/test_gcs.py`` keeps measuring that), so without this no exclusive create, done marker or
lease could be tested on ``gs://``. The emulator serves one request at a time, so the check and the create are
atomic. Only the check is ours; storing, listing, reading and deleting are the emulator's.
"""

from __future__ import annotations

import os
import signal
import sys
from http import HTTPStatus

PRECONDITION_FAILED = {"error": {"code": 412, "message": "At least one of the pre-conditions you specified did not "
                                 "hold.", "errors": [{"reason": "conditionNotMet", "domain": "global"}]}}


def _upload_name(request) -> str | None:
    """The object an upload request creates: ``?name=``, else the name in its metadata part."""
    if "name" in request.query:
        return request.query["name"][0]
    data = request.data
    meta = data.get("meta") if isinstance(data, dict) else None
    if isinstance(meta, dict):
        return meta.get("name")
    return data.get("name") if isinstance(data, dict) else None


def honour_if_generation_match(objects, not_found) -> None:
    """Wrap the emulator's upload handler ``objects.insert`` with the ``ifGenerationMatch`` check. Must run
    before ``gcp_storage_emulator.server`` is imported: its routing table holds the handler functions."""
    insert = objects.insert

    def checked_insert(request, response, storage, *args, **kwargs):
        wanted = request.query.get("ifGenerationMatch")
        name = _upload_name(request) if wanted else None
        if wanted and name:
            try:
                live = str(storage.get_file_obj(request.params["bucket_name"], name).get("generation"))
            except not_found:
                live = "0"  # no live object (or no bucket: the emulator's own handler answers 404)
            if live != wanted[0] and not (wanted[0] == "0" and live == "0"):
                response.status = HTTPStatus.PRECONDITION_FAILED
                response.json(PRECONDITION_FAILED)
                return None
        return insert(request, response, storage, *args, **kwargs)

    objects.insert = checked_insert


def main(port: int) -> None:
    from gcp_storage_emulator.exceptions import NotFound
    from gcp_storage_emulator.handlers import objects

    honour_if_generation_match(objects, NotFound)
    from gcp_storage_emulator.server import create_server

    server = create_server("127.0.0.1", port, in_memory=True)
    # in memory, nothing to save: end at once (a graceful stop could wait on the server thread for ever)
    signal.signal(signal.SIGTERM, lambda *_: os._exit(0))
    server.start()
    print("ready", flush=True)
    while True:
        signal.pause()


if __name__ == "__main__":
    main(int(sys.argv[1]))
