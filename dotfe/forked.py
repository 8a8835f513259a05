"""Independent steps of one computation on forked worker processes.

The traces after fabrication (critical pressure, critical field, blocking force, each with its
Fourier-mode check) and the pressure levels start from the same fabricated dot and do not read
each other's results. Forked workers inherit that state (the model, its meshes, the compiled
loops), so nothing large is pickled: a task is a closure the workers find in ``_TASKS`` by its
index, and only what it returns (plain data) comes back. A task may have a follow-up, a
function (also in place before the fork) of its result, queued as soon as that result is back:
a long step split in two whose second half another worker can take. Where the platform cannot
fork, or one worker is asked for, the tasks run here one after the other; the results are the
same and in the same order either way (``tests/test_characterize.py``).
"""
import multiprocessing
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

_TASKS = ()          # the closures of the current ``run_tasks``, set before the workers fork
_THEN = {}           # their follow-ups, by task index


def _call(index):
    return _TASKS[index]()


def _follow(index, result):
    return _THEN[index](result)


def can_fork():
    return "fork" in multiprocessing.get_all_start_methods()


def run_tasks(tasks, workers=1, then=None):
    """[task() for task in tasks], in that order, then for each index i of ``then`` (in the
    order of its keys) then[i](tasks[i]()); with ``workers`` > 1 on forked processes (tasks are
    taken in the order given, a follow-up as soon as its task is done: put the longest
    first)."""
    global _TASKS, _THEN
    tasks, then = list(tasks), dict(then or {})
    if workers <= 1 or len(tasks) + len(then) <= 1 or not can_fork():
        results = [task() for task in tasks]
        return results + [follow(results[i]) for i, follow in then.items()]
    _TASKS, _THEN = tuple(tasks), then
    try:
        context = multiprocessing.get_context("fork")
        with ProcessPoolExecutor(max_workers=min(workers, len(tasks) + len(then)),
                                 mp_context=context) as pool:
            futures = {pool.submit(_call, i): ("task", i) for i in range(len(tasks))}
            results, followed = {}, {}
            pending = set(futures)
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    kind, i = futures[future]
                    (results if kind == "task" else followed)[i] = future.result()
                    if kind == "task" and i in then:
                        nxt = pool.submit(_follow, i, results[i])
                        futures[nxt] = ("then", i)
                        pending.add(nxt)
            return [results[i] for i in range(len(tasks))] + [followed[i] for i in then]
    finally:
        _TASKS, _THEN = (), {}
