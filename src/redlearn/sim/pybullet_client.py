"""What every PyBullet backend does with its DIRECT client: close it once, as a context
manager, and at garbage collection (best effort)."""

from __future__ import annotations

import pybullet as p


class PyBulletClient:
    """Mixin for a backend holding a PyBullet client id in ``self.cid`` (-1 once closed)."""

    cid: int

    def close(self) -> None:
        if self.cid >= 0 and p.isConnected(self.cid):
            p.disconnect(self.cid)
        self.cid = -1

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self) -> None:  # pragma: no cover - best effort
        try:
            self.close()
        except Exception:
            pass
