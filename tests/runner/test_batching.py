"""The executor's generic part (gsnbv_jax.batching): fixed-width batches padded with
their first item and the padding dropped, outputs in item order, and in one process the
share is every item and the gather hands them back as they were."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np

from gsnbv_jax import batching


def test_a_short_batch_is_padded_with_its_first_item():
    np.testing.assert_array_equal(batching.padded(np.array([4, 5]), 4), [4, 5, 4, 4])
    np.testing.assert_array_equal(batching.padded(np.array([7]), 1), [7])
    assert batching.device_multiple(3) == 3 * jax.local_device_count()  # one device: 3


def test_chunks_run_every_item_once_in_order_at_one_width():
    values = np.arange(10, 17, dtype=np.float32)  # 7 items
    shapes = []

    def run(x, y):
        shapes.append(x.shape)
        return x * 2 + y, jnp.sum(x) + jnp.zeros_like(x)

    done = list(batching.chunks(run, len(values), 3, lambda pad: (values[pad], np.ones(len(pad)))))
    assert [c.index.tolist() for c in done] == [[0, 1, 2], [3, 4, 5], [6]]
    assert shapes == [(3,)] * 3  # the last batch padded to the width
    doubled, sums = batching.concatenate([c.output for c in done])
    np.testing.assert_array_equal(doubled, values * 2 + 1)  # the padding dropped
    assert sums[-1] == 3 * values[6]  # padded with copies of the batch's first item
    assert all(isinstance(a, np.ndarray) for c in done for a in c.output)


def test_one_process_shares_every_item_and_gathers_them_back():
    items = list("abcde")
    assert batching.share(items) == items
    tree = {"x": np.arange(5.0), "y": np.arange(10).reshape(5, 2)}
    got = batching.gather(tree, len(items))  # the barrier and the all-gather, one process
    np.testing.assert_array_equal(got["x"], tree["x"])
    np.testing.assert_array_equal(got["y"], tree["y"])
