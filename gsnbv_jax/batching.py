"""The executor's generic part: a list of items run in fixed-width batches on every local
device, and shared out over the processes of a ``jax.distributed`` run.

The runner runs its trials through it (``runner.run_trials``: the chunks executor's loop,
the slots executor's mesh and shardings, the processes' shares) and the ring oracle its
views (``curation.oracle``), so that padding, sharding and gathering are written once.
It knows nothing of what an item is: a caller maps a batch's item positions to its
arguments.

* A batch is ``width`` items (``device_multiple``: a multiple of the local device
  count), sharded along its leading axis over the local devices (``mesh``, ``sharded``).
* ``chunks`` runs a list of items in batches, in order; a short last batch is padded
  with copies of its first item (``padded``) and the padding dropped, so every call has
  one shape and the program compiles once. Outputs come back as numpy arrays.
* Under ``jax.distributed`` each process runs items p, p + P, p + 2P, ... (``share``)
  and ``gather`` hands every process all the results, in item order (the collectives
  set up by ``open_collectives`` when the processes join).
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable, Iterator, Sequence
from typing import Any, NamedTuple

import jax
import numpy as np
from jax.experimental import multihost_utils
from jax.sharding import Mesh, NamedSharding, PartitionSpec

AXIS = "batch"  # the mesh's one axis: the items of a batch


def mesh() -> Mesh:
    """This process's devices on one axis, ``AXIS``."""
    return Mesh(np.array(jax.local_devices()), (AXIS,))


def sharded() -> NamedSharding:
    """A batch split along its leading axis over the local devices."""
    return NamedSharding(mesh(), PartitionSpec(AXIS))


def replicated() -> NamedSharding:
    """A whole copy on every local device (the tables a batch indexes into)."""
    return NamedSharding(mesh(), PartitionSpec())


def device_multiple(n: int) -> int:
    """``n`` rounded up to a multiple of the local device count (a batch's width)."""
    devices = jax.local_device_count()
    return int(-(-n // devices) * devices)


def padded(index: np.ndarray, width: int) -> np.ndarray:
    """``index`` (item positions) padded to ``width`` with copies of its first entry."""
    return np.concatenate([index, np.full(width - len(index), index[0])])


class Chunk(NamedTuple):
    """One batch run by ``chunks``."""

    index: np.ndarray  # the positions of the items it ran
    output: Any  # their outputs, numpy arrays (the padding dropped)
    run_s: float  # the call's seconds, until its outputs were ready


def chunks(
    run: Callable, n_items: int, width: int, args_of: Callable[[np.ndarray], Any]
) -> Iterator[Chunk]:
    """Items 0 .. n_items - 1 in batches of ``width``, in order: ``run(*args)`` on
    ``args_of(positions)`` (the positions padded to ``width``) sharded along the batch."""
    for lo in range(0, n_items, width):
        index = np.arange(lo, min(lo + width, n_items))
        args = jax.device_put(args_of(padded(index, width)), sharded())
        t0 = time.perf_counter()
        out = jax.block_until_ready(run(*args))
        run_s = time.perf_counter() - t0
        real = len(index)
        yield Chunk(index, jax.tree.map(lambda a: np.asarray(a)[:real], out), run_s)  # noqa: B023


def concatenate(outputs: Sequence[Any]) -> Any:
    """Batches' outputs (pytrees of numpy arrays) joined along the batch axis."""
    return jax.tree.map(lambda *xs: np.concatenate(xs), *outputs)


def share(items: Sequence) -> list:
    """This process's items: p, p + P, p + 2P, ... of P processes, padded with copies of
    its first to the same count in every process (equal shapes for ``gather``)."""
    count, index = jax.process_count(), jax.process_index()
    mine = list(items[index::count])
    per = -(-len(items) // count)
    return mine + [mine[0]] * (per - len(mine))


_GATHERS = itertools.count()  # barrier names: one per gather, the same in every process


def open_collectives() -> None:
    """Set up the CPU collectives (Gloo) of every process's devices now, just after
    ``jax.distributed.initialize``, while the processes are together (the first use of
    the backend waits for every process). Gloo gives a new context 30 s to find every
    process ("Gloo context initialization failed: ... GetKeyValue() timed out"), which a
    process still compiling or running its share exceeds on a loaded machine; a context
    set up here waits as long as a share takes (``gather``'s barrier). A run that calls
    ``jax.distributed.initialize`` itself should call this too."""
    multihost_utils.sync_global_devices("gsnbv_jax.open_collectives")


def gather(tree: Any, n_items: int) -> Any:
    """Every process's results of its ``share`` (leading axis: its items), as numpy
    arrays in item order, in every process.

    Each process first waits at a barrier until every one has finished its share, as
    shares take unequal times (a process compiling or running late on a loaded machine).
    ``multihost_utils.sync_global_devices`` is JAX's public barrier and takes no timeout
    (the coordination service's barrier, which took one, is reached only through JAX's
    private client). It is itself a small all-gather over the CPU collectives: once
    ``open_collectives`` has set them up it waited 75 s for a late process on jax 0.11.2
    (two processes on one CPU host); without, it gives up after 30 s."""
    multihost_utils.sync_global_devices(f"gsnbv_jax.gather_{next(_GATHERS)}")
    gathered = multihost_utils.process_allgather(tree)  # (P, per, ...)
    count = jax.process_count()
    order = [(i % count, i // count) for i in range(n_items)]
    return jax.tree.map(lambda a: np.stack([np.asarray(a)[p, j] for p, j in order]), gathered)
