"""The GIL is released in long C++ calls, and two computations can run in two threads."""

import threading

import numpy as np

import modalcpp as mc
from thread_helpers import in_two_threads


def random_pair(n, seed):
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, n))
    b = rng.standard_normal((n, n))
    return a @ a.T + n * np.eye(n), b @ b.T + 0.1 * np.eye(n)


def test_solve_modes_releases_the_gil():
    M, K = random_pair(500, 0)
    state = {"in_call": False, "done": False}

    def worker():
        state["in_call"] = True
        mc.solve_modes(M, K)
        state["in_call"] = False
        state["done"] = True

    th = threading.Thread(target=worker)
    count = 0
    th.start()
    while not state["done"]:
        if state["in_call"]:
            count += 1
    th.join()
    # With the GIL held for the whole call this loop could not run while the worker is
    # inside C++ (hundreds of ms); released, it spins freely.
    assert count > 10_000, count


def test_two_threads_give_the_sequential_answers():
    pairs = [random_pair(120, s) for s in (1, 2)]
    expected = [mc.solve_modes(M, K).omega for M, K in pairs]
    def run(i):
        return [mc.solve_modes(*pairs[i]).omega for _ in range(5)][-1]

    got = in_two_threads(run)
    for g, e in zip(got, expected):
        np.testing.assert_array_equal(g, e)
