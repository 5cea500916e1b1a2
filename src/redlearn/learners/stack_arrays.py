"""Small fixed-size scratch arrays on the stack of a numba kernel.

``carray(stack_f64(N), shape)`` inside a kernel gives a float64 array of ``N`` elements
(``N`` a compile-time constant) allocated on the kernel's stack (an LLVM ``alloca`` in its
entry block): no heap allocation, no reference counting, and, unlike a slice of an argument,
the compiler knows it aliases none of the kernel's array arguments, so it can keep its
elements in registers across stores to those arrays. The values are undefined until written.
"""

from __future__ import annotations

from numba import types
from numba.core import cgutils
from numba.extending import intrinsic


@intrinsic
def stack_f64(typingctx, count):
    """Pointer to ``count`` (an integer literal) uninitialised float64 values on the stack."""
    if not isinstance(count, types.IntegerLiteral) or count.literal_value < 1:
        return None
    size = count.literal_value
    sig = types.CPointer(types.float64)(count)

    def codegen(context, builder, signature, args):
        return cgutils.alloca_once(builder, context.get_value_type(types.float64), size=size)

    return sig, codegen
