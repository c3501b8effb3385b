"""The GIL is released in long C++ calls, and two computations can run in two threads."""

import itertools
import threading
import time

import numpy as np
import pytest

import modalcpp as mc
from thread_helpers import in_two_threads


def random_pair(n, seed):
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, n))
    b = rng.standard_normal((n, n))
    return a @ a.T + n * np.eye(n), b @ b.T + 0.1 * np.eye(n)


class Spinner:
    """A pure-Python thread counting as fast as the GIL lets it."""

    def __init__(self):
        self.count = 0
        self.stop = False
        self.thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        while not self.stop:
            self.count += 1

    def rate_during(self, call):
        """Counts per second of wall time while `call()` runs in this (the main) thread."""
        c0, t0 = self.count, time.perf_counter()
        call()
        t1, c1 = time.perf_counter(), self.count
        return (c1 - c0) / (t1 - t0), t1 - t0


def holds_the_gil(seconds):
    """A C call that keeps the GIL for about `seconds` (no bytecode runs inside sum over
    itertools.repeat, so the interpreter never switches threads)."""
    n = 1_000_000
    t0 = time.perf_counter()
    sum(itertools.repeat(1, n))
    per_item = (time.perf_counter() - t0) / n
    count = int(seconds / max(per_item, 1e-10))
    return lambda: sum(itertools.repeat(1, count))


@pytest.mark.parametrize("which", ["solve_modes", "simulate"])
def test_long_calls_release_the_gil(which):
    # While the main thread is inside the C++ call, a Python thread keeps counting at a
    # good fraction of its free rate; inside a call holding the GIL (the baseline, same
    # test and machine load) it cannot count at all.
    if which == "solve_modes":
        M, K = random_pair(500, 0)
        call = lambda: mc.solve_modes(M, K)  # noqa: E731
    else:
        model = mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.3))
        call = lambda: model.simulate(0.05, dt=2.5e-8, output_dt=1e-4)  # noqa: E731
    spinner = Spinner()
    spinner.thread.start()
    try:
        free, _ = spinner.rate_during(lambda: time.sleep(0.3))
        cpp, t_cpp = spinner.rate_during(call)
        # Long enough that the hand-over of the GIL at its start (up to one switch
        # interval, 5 ms, during which the spinner still counts) is below 2 % of it.
        held, t_held = spinner.rate_during(holds_the_gil(max(t_cpp, 0.5)))
    finally:
        spinner.stop = True
        spinner.thread.join()
    print(f"\n{which}: spinner rate free {free:.3g}/s, during the C++ call {cpp:.3g}/s "
          f"({t_cpp:.2f} s), during a GIL-holding call {held:.3g}/s ({t_held:.2f} s)")
    assert held < 0.05 * free   # the baseline can tell a held GIL
    assert cpp > 0.15 * free    # released: the spinner ran during the call
    assert cpp > 5 * held


def test_two_threads_give_the_sequential_answers():
    pairs = [random_pair(120, s) for s in (1, 2)]
    expected = [mc.solve_modes(M, K).omega for M, K in pairs]
    def run(i):
        return [mc.solve_modes(*pairs[i]).omega for _ in range(5)][-1]

    got = in_two_threads(run)
    for g, e in zip(got, expected):
        np.testing.assert_array_equal(g, e)
