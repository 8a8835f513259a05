"""Independent steps of one computation on forked worker processes.

The traces after fabrication (critical pressure, critical field, blocking force, each with its
Fourier-mode check) and the pressure levels start from the same fabricated dot and do not read
each other's results. Forked workers inherit that state (the model, its meshes, the compiled
loops), so nothing large is pickled: a task is a closure the workers find in ``_TASKS`` by its
index, and only what it returns (plain data) comes back. Where the platform cannot fork, or
one worker is asked for, the tasks run here one after the other; the results are the same
and in the same order either way (``tests/test_characterize.py``).
"""
import multiprocessing
from concurrent.futures import ProcessPoolExecutor

_TASKS = ()          # the closures of the current ``run_tasks``, set before the workers fork


def _call(index):
    return _TASKS[index]()


def can_fork():
    return "fork" in multiprocessing.get_all_start_methods()


def run_tasks(tasks, workers=1):
    """[task() for task in tasks], in that order; with ``workers`` > 1 on forked processes
    (tasks are taken in the order given: put the longest first)."""
    global _TASKS
    tasks = list(tasks)
    if workers <= 1 or len(tasks) <= 1 or not can_fork():
        return [task() for task in tasks]
    _TASKS = tuple(tasks)
    try:
        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(max_workers=min(workers, len(tasks)),
                                 mp_context=context) as pool:
            return list(pool.map(_call, range(len(tasks))))
    finally:
        _TASKS = ()
