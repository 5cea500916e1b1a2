"""Single-sample XCSF calls at a few microseconds: the model's arrays in one flat block, and
compiled one-sample kernels that take that block.

A control loop calls ``update(z, x, y)`` and ``predict_J(z)`` once per step. Through the batch
kernels such a call costs tens of microseconds, most of it Python and numba dispatch: numba
types and unboxes every array of the ``Pop`` and ``Work`` named tuples at each call (some
30 arrays, ~0.2 µs each). Here every array of the model (training population, its scratch
space, the evaluation scratch space, the GA offspring, the parameter vector, the z bounds, the
evaluation generator) is a view into one float64 block (the int64, uint64 and bool arrays
reinterpret their own, disjoint, 64-byte aligned stretches of it). The one-sample kernels take
the block and the sample, rebuild the named tuples inside the compiled code from a table of
offsets and shapes at the head of the block, and run the very kernels of the batch path
(``learn_step``, ``predict_sample``, ``jacobian_sample``), so the numbers, the population and
the generator states are the same, bit for bit.

The kernels are compiled (or loaded from numba's cache) on first use, for one signature only
(1-D C-contiguous writeable float64 inputs): numba's dispatcher rejects anything else with a
TypeError, on which the caller takes its general path. They check the sample (lengths, NaN/inf,
the range of the normalised z) before touching the model and return a non-zero code if it is
bad; the caller then lets the general path raise its error message.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import carray, njit, types
from numba.extending import intrinsic

from redlearn import numba_cache  # noqa: F401  (grouped cache stamp, first)
from redlearn.learners.xcsf.core import jacobian_sample, learn_step, predict_sample
from redlearn.learners.xcsf.population import Pop, Work, init_work, pop_spec, work_spec

# Header (int64, at the start of the block): the dimensions, then the slot table, one row per
# array.
H_DZ = 0
H_DX = 1
H_DY = 2
H_NORM = 3  # 1 if z is normalised with the z bounds
H_TABLE = 4
SLOT_WIDTH = 7  # offset in the block (float64 words), shape padded with 1s to 4-D, ndim, dtype

# Slots: the fields of a Pop (8) or a Work (7) are consecutive from the group's first slot.
G_POP = 0
G_WORK = 8
G_EVAL = 15
G_OFF = 22
S_PAR = 30
S_ZLOW = 31
S_ZSCALE = 32
S_ZN = 33  # the normalised z
S_EVAL_STATE = 34  # the evaluation generator (never advanced)
S_EVAL_RNG = 35  # the copy of it that one evaluation advances
N_SLOTS = 36
HEADER = H_TABLE + SLOT_WIDTH * N_SLOTS

#: the code the kernels return for a good sample, and for one that the general path must see
OK = 0
BAD = 1

_ALIGN = 8  # words: every array starts on a 64-byte boundary of the block
_DTYPES = (np.float64, np.int64, np.uint64, np.bool_)  # the dtype codes of the slot table


class Model(NamedTuple):
    """The model's arrays (views into ``block``)."""

    pop: Pop
    work: Work
    eval_work: Work
    off: Pop
    par: np.ndarray
    z_low: np.ndarray
    z_scale: np.ndarray
    eval_state: np.ndarray
    block: np.ndarray  # float64, holds all of the above and the slot table


def _words(n_bytes: int) -> int:
    return -(-n_bytes // (8 * _ALIGN)) * _ALIGN


def alloc_model(cap: int, dz: int, dx: int, na: int, dy: int, dp: int, n_par: int,
                normalise: bool) -> Model:  # fmt: skip
    """Zeroed arrays of a model (population capacity ``cap``, the GA offspring 2 rows), all in
    one block, with the slot table filled in."""
    groups = {G_POP: pop_spec(cap, dz, na, dy, dp), G_WORK: work_spec(cap, dz, dy, dp),
              G_EVAL: work_spec(cap, dz, dy, dp), G_OFF: pop_spec(2, dz, na, dy, dp)}  # fmt: skip
    slots: list[tuple[tuple, type]] = []
    for g, spec in groups.items():
        assert len(slots) == g
        slots += list(spec.values())
    slots += [((n_par,), np.float64), ((dz,), np.float64), ((dz,), np.float64),
              ((dz,), np.float64), ((1,), np.uint64), ((1,), np.uint64)]  # fmt: skip
    assert len(slots) == N_SLOTS
    offsets = [_words(8 * HEADER)]
    for shape, d in slots:
        offsets.append(offsets[-1] + _words(int(np.prod(shape)) * np.dtype(d).itemsize))
    block = np.zeros(offsets.pop())
    head = block[:HEADER].view(np.int64)
    head[H_DZ], head[H_DX], head[H_DY], head[H_NORM] = dz, dx, dy, int(normalise)
    for k, ((shape, d), o) in enumerate(zip(slots, offsets, strict=True)):
        row = H_TABLE + SLOT_WIDTH * k
        head[row] = o
        head[row + 1 : row + 5] = (*shape, *(1,) * (4 - len(shape)))
        head[row + 5] = len(shape)
        head[row + 6] = _DTYPES.index(d)
    m = model_views(block)
    init_work(m.work)
    init_work(m.eval_work)
    return m


def model_views(block: np.ndarray) -> Model:
    """The arrays of a model as numpy views into its block (read from the slot table; what
    :func:`alloc_model` gives, and how a copied or unpickled model gets its views back)."""
    head = block[:HEADER].view(np.int64)
    views = []
    for k in range(N_SLOTS):
        row = H_TABLE + SLOT_WIDTH * k
        o = int(head[row])
        shape = tuple(int(n) for n in head[row + 1 : row + 1 + int(head[row + 5])])
        d = np.dtype(_DTYPES[int(head[row + 6])])
        n = int(np.prod(shape))
        views.append(block[o : o + _words(n * d.itemsize)].view(d)[:n].reshape(shape))
    pop, work, ev, off = (views[g : g + n] for g, n in ((G_POP, 8), (G_WORK, 7), (G_EVAL, 7),
                                                        (G_OFF, 8)))  # fmt: skip
    return Model(
        pop=Pop(*pop), work=Work(*work), eval_work=Work(*ev), off=Pop(*off), par=views[S_PAR],
        z_low=views[S_ZLOW], z_scale=views[S_ZSCALE], eval_state=views[S_EVAL_STATE],
        block=block,
    )  # fmt: skip


# ------------------------------------------------------------------ views in compiled code
# The views are ``carray``s on the block's memory: no reference counting and no reshape, so
# that rebuilding the ~25 arrays costs nanoseconds (sliced and reshaped views cost ~50 ns
# each). They do not own the memory and never outlive the kernel call, whose argument keeps
# the block alive. Their type is the ordinary C-contiguous array type, so the batch kernels'
# compiled code is reused as is. Each stretch of the block is only ever accessed as its own
# dtype (here and through the numpy views of :func:`alloc_model`).
@intrinsic
def _at(typingctx, block, offset, dtype):  # type: ignore[no-untyped-def]
    """Pointer to word ``offset`` of the float64 block, as a pointer to ``dtype``."""
    sig = types.CPointer(dtype.dtype)(block, offset, dtype)

    def codegen(context, builder, sig, args):  # type: ignore[no-untyped-def]
        ary = context.make_array(sig.args[0])(context, builder, args[0])
        ptr = builder.gep(ary.data, [args[1]])
        return builder.bitcast(ptr, context.get_value_type(sig.return_type))

    return sig, codegen


@njit(cache=True, inline="always")
def _head(block: np.ndarray) -> np.ndarray:
    return carray(_at(block, 0, np.int64), (HEADER,))


@njit(cache=True, inline="always")
def _v1(block: np.ndarray, h: np.ndarray, s: int, dtype) -> np.ndarray:  # type: ignore[no-untyped-def]
    r = H_TABLE + SLOT_WIDTH * s
    return carray(_at(block, h[r], dtype), (h[r + 1],))


@njit(cache=True, inline="always")
def _v2(block: np.ndarray, h: np.ndarray, s: int, dtype) -> np.ndarray:  # type: ignore[no-untyped-def]
    r = H_TABLE + SLOT_WIDTH * s
    return carray(_at(block, h[r], dtype), (h[r + 1], h[r + 2]))


@njit(cache=True, inline="always")
def _v3(block: np.ndarray, h: np.ndarray, s: int) -> np.ndarray:
    r = H_TABLE + SLOT_WIDTH * s
    return carray(_at(block, h[r], np.float64), (h[r + 1], h[r + 2], h[r + 3]))


@njit(cache=True, inline="always")
def _v4(block: np.ndarray, h: np.ndarray, s: int) -> np.ndarray:
    r = H_TABLE + SLOT_WIDTH * s
    return carray(_at(block, h[r], np.float64), (h[r + 1], h[r + 2], h[r + 3], h[r + 4]))


@njit(cache=True, inline="always")
def pop_view(block: np.ndarray, h: np.ndarray, g: int) -> Pop:
    f, i = np.float64, np.int64
    return Pop(_v2(block, h, g, f), _v4(block, h, g + 1), _v3(block, h, g + 2),
               _v3(block, h, g + 3), _v2(block, h, g + 4, f), _v1(block, h, g + 5, i),
               _v1(block, h, g + 6, i), _v1(block, h, g + 7, np.uint64))  # fmt: skip


@njit(cache=True, inline="always")
def work_view(block: np.ndarray, h: np.ndarray, g: int) -> Work:
    f, i = np.float64, np.int64
    return Work(_v2(block, h, g, f), _v1(block, h, g + 1, i), _v1(block, h, g + 2, i),
                _v2(block, h, g + 3, np.bool_), _v1(block, h, g + 4, i), _v2(block, h, g + 5, f),
                _v2(block, h, g + 6, f))  # fmt: skip


@njit(cache=True, inline="always")
def _finite(a: np.ndarray) -> bool:
    for k in range(a.shape[0]):
        if not np.isfinite(a[k]):
            return False
    return True


@njit(cache=True, inline="always")
def condition_input(block: np.ndarray, h: np.ndarray, z: np.ndarray) -> tuple[bool, np.ndarray]:
    """(ok, z in [0, 1]^dz): z normalised as the general path does, (z − z_low) / (z_high −
    z_low), and checked (length, NaN/inf, range) as :func:`.core.check_inputs` does."""
    zn = _v1(block, h, S_ZN, np.float64)
    if z.shape[0] != h[H_DZ]:
        return False, zn
    if h[H_NORM] != 0:
        lo = _v1(block, h, S_ZLOW, np.float64)
        sc = _v1(block, h, S_ZSCALE, np.float64)
        for k in range(zn.shape[0]):
            zn[k] = (z[k] - lo[k]) / sc[k]
    else:
        for k in range(zn.shape[0]):
            zn[k] = z[k]
    for k in range(zn.shape[0]):
        v = zn[k]
        if not np.isfinite(v) or v < 0.0 or v > 1.0:
            return False, zn
    return True, zn


@njit(cache=True, inline="always")
def _eval_rng(block: np.ndarray, h: np.ndarray) -> np.ndarray:
    """A fresh copy of the evaluation generator, as the general path makes for each call."""
    rng = _v1(block, h, S_EVAL_RNG, np.uint64)
    rng[0] = _v1(block, h, S_EVAL_STATE, np.uint64)[0]
    return rng


_F = "float64[::1]"


# ------------------------------------------------------------------ the one-sample calls
def _update_one(block: np.ndarray, z: np.ndarray, x: np.ndarray, y: np.ndarray,
               out: np.ndarray) -> int:  # fmt: skip
    """Learn (z, x, y) as ``learn_stream`` does one row; out = the prediction before."""
    h = _head(block)
    ok, zn = condition_input(block, h, z)
    if not ok or x.shape[0] != h[H_DX] or y.shape[0] != h[H_DY] or out.shape[0] != h[H_DY]:
        return BAD
    if not (_finite(x) and _finite(y)):
        return BAD
    pop = pop_view(block, h, G_POP)
    work = work_view(block, h, G_WORK)
    off = pop_view(block, h, G_OFF)
    learn_step(pop, work, off, _v1(block, h, S_PAR, np.float64), zn, x, y, out)
    return OK


def _predict_one(block: np.ndarray, z: np.ndarray, x: np.ndarray, out: np.ndarray) -> int:
    """out = XCSF_predict(M, z, x), as ``predict_batch`` does one row."""
    h = _head(block)
    ok, zn = condition_input(block, h, z)
    if not ok or x.shape[0] != h[H_DX] or out.shape[0] != h[H_DY] or not _finite(x):
        return BAD
    pop = pop_view(block, h, G_POP)
    ev = work_view(block, h, G_EVAL)
    predict_sample(pop, ev, _v1(block, h, S_PAR, np.float64), zn, x, out, _eval_rng(block, h))
    return OK


def _jacobian_one(block: np.ndarray, z: np.ndarray, out: np.ndarray) -> int:
    """out (y_dim, x_dim) = Ĵ(z), as ``jacobian_batch`` does one row."""
    h = _head(block)
    ok, zn = condition_input(block, h, z)
    if not ok or out.shape[0] != h[H_DY] or out.shape[1] != h[H_DX]:
        return BAD
    pop = pop_view(block, h, G_POP)
    ev = work_view(block, h, G_EVAL)
    jacobian_sample(pop, ev, _v1(block, h, S_PAR, np.float64), zn, out, _eval_rng(block, h))
    return OK


_KERNELS = {
    "update_one": (_update_one, f"int64({_F}, {_F}, {_F}, {_F}, {_F})"),
    "predict_one": (_predict_one, f"int64({_F}, {_F}, {_F}, {_F})"),
    "jacobian_one": (_jacobian_one, f"int64({_F}, {_F}, float64[:, ::1])"),
}


def __getattr__(name: str):  # type: ignore[no-untyped-def]
    """``update_one``, ``predict_one``, ``jacobian_one``: compiled for their one signature (or
    loaded from numba's cache) on first use, not at import (loading them takes ~0.25 s each)."""
    if name not in _KERNELS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    fn, sig = _KERNELS[name]
    kernel = njit(sig, cache=True)(fn)
    globals()[name] = kernel
    return kernel
