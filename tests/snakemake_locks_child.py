"""Three Snakemake lock holders in one tree, in a fresh interpreter (tests/test_snakemake_locks.py).

``python snakemake_locks_child.py ROOT shared|plain``: with ``shared``, redlearn's
:func:`~redlearn.snakemake_locks.share_lock_folder` is installed first; with ``plain``, Snakemake
is as shipped. Run A holds its locks; run B is created (its folder made, its DAG being built);
A ends; B locks; run C locks; B ends. Prints, as JSON, what B's locking raised and the locks
that are on disk at the end.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from snakemake.persistence.file import FilePersistence

root, mode = Path(sys.argv[1]), sys.argv[2]
if mode == "shared":
    from redlearn.snakemake_locks import share_lock_folder

    share_lock_folder()
path = root / ".snakemake"


def lock(run: FilePersistence, name: str) -> None:
    run._write_locks("input", [f"data/{name}.npz"])
    run._write_locks("output", [f"results/{name}.json", f"models/{name}.npz"])


a = FilePersistence(path=path)
lock(a, "a")
b = FilePersistence(path=path)  # starting
a.unlock()  # A ends
error = None
try:
    lock(b, "b")
except OSError as exc:
    error = type(exc).__name__
c = FilePersistence(path=path)
lock(c, "c")
b.unlock()  # B ends; C goes on
left = sorted(f"{kind}:{key}" for kind, key in FilePersistence(path=path)._read_locks())
print(json.dumps({"error": error, "left": left,
                  "files": sorted(p.name for p in (path / "locks").glob("*"))}))
