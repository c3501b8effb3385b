"""Running the same kind of work in two threads at once (GIL released in C++)."""

import threading


def in_two_threads(work):
    """Calls ``work(0)`` and ``work(1)`` concurrently; returns ``[work(0), work(1)]``."""
    results = [None, None]

    def run(i):
        results[i] = work(i)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    return results
