"""Running one function over many seeded scenes on every core, with progress on standard error.

Each scene runs in a worker process of its own world (a simulated scene renders on one core), so the
pool has as many workers as the machine has cores, at most MAX_WORKERS unless AMB_WORKERS says
otherwise. The workers are spawned, not forked: a forked renderer context is not safe to use.
"""
import multiprocessing
import os
import sys
from concurrent.futures import ProcessPoolExecutor, as_completed

from tqdm import tqdm

MAX_WORKERS = 2


def worker_count():
    requested = os.environ.get("AMB_WORKERS")
    if requested is not None:
        if not requested.isdigit() or int(requested) < 1:
            raise SystemExit(f"AMB_WORKERS must be a whole number >= 1, got {requested!r}")
        return int(requested)
    return max(1, min(MAX_WORKERS, os.cpu_count() or 1))


def run_scenes(function, arguments, what):
    """[function(a) for a in arguments], computed by a pool of worker processes (function must be a
    module-level function); `what` names the scenes in the progress bar."""
    arguments = list(arguments)
    results = [None] * len(arguments)
    workers = min(worker_count(), len(arguments)) or 1
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {pool.submit(function, argument): i for i, argument in enumerate(arguments)}
        for future in tqdm(as_completed(futures), total=len(futures), desc=what, unit="scene", file=sys.stderr):
            results[futures[future]] = future.result()
    return results
