"""A software prefetch for numba kernels: ``prefetch(A, i, j, k)`` asks the CPU to bring the
cache line holding ``A[i, j, k]`` (a 3-D array) towards the core, and returns at once.

It changes no value (a prefetch cannot fault, even out of bounds, and writes nothing); it is
for loops that jump between records the hardware prefetcher cannot guess, e.g. the LWPR update
going through the receptive fields listed as active: the next record's lines are requested
while the current record is updated.
"""

from __future__ import annotations

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic


@intrinsic
def prefetch(typingctx, ary, i, j, k):
    """Prefetch (for reading, into every cache level) the line of ``ary[i, j, k]``."""
    if not (isinstance(ary, types.Array) and ary.ndim == 3
            and all(isinstance(t, types.Integer) for t in (i, j, k))):
        return None
    sig = types.void(ary, i, j, k)

    def codegen(context, builder, signature, args):
        aryty = signature.args[0]
        a = context.make_array(aryty)(context, builder, args[0])
        idx = [context.cast(builder, v, t, types.intp)
               for v, t in zip(args[1:], signature.args[1:], strict=True)]
        ptr = cgutils.get_item_pointer(context, builder, aryty, a, idx, wraparound=False)
        i8p = ir.IntType(8).as_pointer()
        i32 = ir.IntType(32)
        fnty = ir.FunctionType(ir.VoidType(), [i8p, i32, i32, i32])
        fn = cgutils.get_or_insert_function(builder.module, fnty, "llvm.prefetch.p0")
        # read (0), highest temporal locality (3), data cache (1)
        builder.call(fn, [builder.bitcast(ptr, i8p), i32(0), i32(3), i32(1)])
        return context.get_dummy_value()

    return sig, codegen
