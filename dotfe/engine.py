"""Where the designs of a surface run: a local process pool, one process, or a Dask cluster.

Used by every command that characterizes many designs (``surface_build``, ``surface_check``,
``surface_stability``); no cluster code of our own.
"""
from concurrent.futures import ProcessPoolExecutor, as_completed


class Engine:
    """A local process pool, one process (workers = 1), or a Dask client: submit and collect."""

    def __init__(self, workers=1, dask_address=None):
        self.client = self.pool = None
        if dask_address:
            try:
                from distributed import Client
            except ImportError:
                raise RuntimeError("--dask needs Dask distributed: pip install "
                                   "'braille-sim[dask]'") from None
            self.client = Client(dask_address, timeout="20s")
        elif workers > 1:
            self.pool = ProcessPoolExecutor(max_workers=workers)

    def run(self, fn, jobs):
        """Yield fn(*job) results as they finish, in whatever order they finish."""
        if self.client is not None:
            from distributed import as_completed as dask_completed
            futures = [self.client.submit(fn, *job, pure=False) for job in jobs]
            for fut in dask_completed(futures):
                yield fut.result()
        elif self.pool is not None:
            futures = [self.pool.submit(fn, *job) for job in jobs]
            for fut in as_completed(futures):
                yield fut.result()
        else:
            for job in jobs:
                yield fn(*job)

    def close(self):
        if self.pool is not None:
            # wait for the pool's threads: shutting down without waiting left them writing to
            # a closed pipe at exit, a traceback after a finished 10-design run (Errno 9)
            self.pool.shutdown(wait=True, cancel_futures=True)
        if self.client is not None:
            self.client.close()
