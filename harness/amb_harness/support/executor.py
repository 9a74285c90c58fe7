"""Running one function over many seeded, independent runs (the scenes of an eval, the worlds of the chain),
with progress on standard error.

Two executors, chosen by AMB_CLUSTER (set by `amb eval` and `amb bench` from --cluster):
- local worker processes by default, one per core, at most MAX_WORKERS unless AMB_WORKERS says otherwise.
  They are spawned, not forked: a forked renderer context is not safe to use.
- a Dask cluster at AMB_CLUSTER=tcp://HOST:PORT (the distributed package's Client). Its workers import the
  function by name, so each must run in a checkout with the same build: `.venv/bin/dask worker
  tcp://HOST:PORT` (the .venv puts the harness and the build's bindings on the path).
A run is seeded by its own arguments and the results come back in the order of the arguments, so the
figures do not depend on the executor.
"""
import multiprocessing
import os
import sys
from concurrent.futures import ProcessPoolExecutor, as_completed

from tqdm import tqdm

MAX_WORKERS = 2
CONNECT_TIMEOUT_S = 20  # how long a cluster run waits for its scheduler


def worker_count():
    requested = os.environ.get("AMB_WORKERS")
    if requested is not None:
        if not requested.isdigit() or int(requested) < 1:
            raise SystemExit(f"AMB_WORKERS must be a whole number >= 1, got {requested!r}")
        return int(requested)
    return max(1, min(MAX_WORKERS, os.cpu_count() or 1))


def run_all(function, arguments, what):
    """[function(a) for a in arguments] on the chosen executor (function must be a module-level function);
    `what` names the runs in the progress bar."""
    arguments = list(arguments)
    address = os.environ.get("AMB_CLUSTER")
    return on_cluster(address, function, arguments, what) if address else on_local_processes(function, arguments, what)


def on_local_processes(function, arguments, what):
    results = [None] * len(arguments)
    workers = min(worker_count(), len(arguments)) or 1
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {pool.submit(function, argument): i for i, argument in enumerate(arguments)}
        for future in tqdm(as_completed(futures), total=len(futures), desc=what, unit="run", file=sys.stderr):
            results[futures[future]] = future.result()
    return results


def on_cluster(address, function, arguments, what):
    from distributed import Client  # only a cluster run needs it
    from distributed import as_completed as completed

    if not address.startswith(("tcp://", "tls://")):
        raise SystemExit(f"amb: the Dask scheduler address {address!r} is not tcp://HOST:PORT or tls://HOST:PORT")
    try:
        client = Client(address, timeout=f"{CONNECT_TIMEOUT_S}s")
    except (OSError, TimeoutError) as why:
        raise SystemExit(f"amb: cannot reach the Dask scheduler at {address}: {why}") from None
    with client:
        # pure=False: equal arguments are still separate runs.
        futures = client.map(function, arguments, pure=False)
        index = {future.key: i for i, future in enumerate(futures)}
        results = [None] * len(arguments)
        for future in tqdm(completed(futures), total=len(futures), desc=f"{what} on {address}", unit="run",
                           file=sys.stderr):
            results[index[future.key]] = future.result()
    return results
