"""The one storage module: every location BooSTer reads or writes (stores, manifests, stage outputs, done
markers, leases, checkpoints) is a string URI handled here — a local path, ``file:///abs``, ``s3://bucket/key``
or ``gs://bucket/key`` — on ``pyarrow.fs``, the filesystem layer Ray Data and Ray Train already use.

Modules, one concept each:

* ``location``    — URIs as strings: local or remote, normalise, join, parent; the only ``Path()`` of a user's location
* ``filesystems`` — the pyarrow filesystem for a URI (S3 from the standard AWS environment, GCS from the standard
  Google one, both with short timeouts)
* ``files``       — info / exists / read / write / list / remove; whole-or-absent writes on every filesystem; a
  local folder rename
* ``walk``        — a folder's tree top down, as ``os.walk`` (one recursive listing on object storage);
  ``TreePath.walk`` is its public face
* ``tree``        — ``TreePath``: a read-only, pathlib-like view of a local folder or a bucket prefix (dataset roots)
* ``local_copy``  — ``local_file``: a local file name for a location, for libraries that open files by name
* ``commit``      — ``create_once``: an exclusive create (local link, S3 ``If-None-Match: *``, GCS generation 0)
* ``lease``       — a writer's exclusive, expiring claim on a folder, built on ``create_once``
* ``s3_client``   — boto3, for conditional puts and marker-free deletes on S3
* ``gcs_client``  — google-cloud-storage (the ``gcs`` extra), for conditional creates, folder listings and
  marker-free deletes on GCS
* ``access``      — the pre-flight check that a location can be read or written, with one-line errors
* ``errors``      — ``StorageError``, ``LeaseHeld``
* ``messages``    — the translation of filesystem errors into one line that names the location and says what to do

Credentials and a custom endpoint come only from the standard AWS environment (``AWS_ACCESS_KEY_ID``,
``AWS_SECRET_ACCESS_KEY``, ``AWS_SESSION_TOKEN``, ``AWS_ENDPOINT_URL``, ``AWS_DEFAULT_REGION``), which pyarrow and
boto3 both read; GCS only from the standard Google environment: ``STORAGE_EMULATOR_HOST`` for a custom endpoint
(an emulator), application-default credentials otherwise (``GOOGLE_APPLICATION_CREDENTIALS``, gcloud's login, the
service account), ``GOOGLE_CLOUD_PROJECT``. The commit protocol built on these is in ``docs/contracts.md``
("Commit protocol").
"""

from booster.storage.access import check_access
from booster.storage.commit import create_once
from booster.storage.errors import LeaseHeld, StorageError
from booster.storage.files import (
    Entry,
    Info,
    exists,
    info,
    is_dir,
    list_dir,
    makedirs,
    open_input,
    open_output,
    read_bytes,
    read_text,
    remove,
    remove_tree,
    rename_folder,
    size,
    write_bytes,
    write_text,
)
from booster.storage.filesystems import STORAGE_ENV_NAMES, STORAGE_ENV_PREFIX, filesystem
from booster.storage.lease import Lease
from booster.storage.local_copy import local_file
from booster.storage.location import (
    basename,
    is_remote,
    join,
    local_or_uri,
    local_path,
    normalize,
    parent,
    scheme,
)
from booster.storage.tree import TreePath

__all__ = [
    "STORAGE_ENV_NAMES", "STORAGE_ENV_PREFIX", "Entry", "Info", "Lease", "LeaseHeld", "StorageError", "TreePath",
    "basename", "check_access", "create_once", "exists", "filesystem", "info", "is_dir", "is_remote", "join",
    "list_dir", "local_file", "local_or_uri", "local_path", "makedirs", "normalize", "open_input", "open_output",
    "parent", "read_bytes", "read_text", "remove", "remove_tree", "rename_folder", "scheme", "size", "write_bytes",
    "write_text",
]
