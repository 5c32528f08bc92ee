"""The streaming line runner of ``batch`` and ``pose-batch``, and the ``--scheduler`` machinery.

:func:`run` reads its input lazily (a file or standard input), sends the lines in chunks of
:data:`CHUNK` to the workers, keeps a bounded number of chunks in flight and writes each chunk's
output lines in input order as soon as it is its turn: memory does not grow with the input.

Where the chunks go (:func:`backend`):

* ``--workers 1``: this process;
* ``--workers K``: K forked worker processes (this process only reads and writes);
* ``--scheduler ADDRESS``: a dask.distributed cluster (``dask scheduler`` / ``dask worker``, with
  p3p_classify installed on the workers); ``--scheduler local:K`` starts a LocalCluster of K
  single-threaded worker processes.  The output is the same bytes whatever the backend.

Interruption and resume:

* On Ctrl-C (SIGINT) or SIGTERM only complete lines are on disk; a one-line summary says how far
  the run got; the exit status is 130 (SIGINT) or 143 (SIGTERM).  A closed output pipe ends quietly.
* ``--resume`` (with ``-o FILE``): the lines already in FILE are kept and the rest of the input
  is appended, so the file ends byte-identical to an uninterrupted run.  Nothing but the output is
  stored; the rule that ties it to the input: a partial last line (a killed run) is cut off, FILE
  may not have more lines than the input, and the first and the last line already in FILE are
  solved again and must be byte-identical to what FILE holds (so the same input and the same
  options); otherwise the run stops with an error and FILE is left as it is.
* A worker process that dies: the chunks it took down are run again, one at a time; a chunk that
  kills its worker a second time gets an error line for each of its lines.  The parent never hangs.
  On a dask cluster the scheduler retries a chunk whose worker died (``local:K``: once) and then
  gives up on it (KilledWorker): its lines get the error.

:func:`ordered_map` is the same machinery for any picklable function over any iterable, for
commands that are not line runners (``dataset`` takes :func:`scheduler_map`); :func:`add_scheduler_argument`
adds ``--scheduler``.

>>> list(ordered_map(abs, [-3, 1, -2]))
[3, 1, 2]
"""
from __future__ import annotations

import logging
import os
import signal
import stat
import sys
from collections import deque
from concurrent.futures import Future

from p3p_classify.errors import InputError, InternalError, describe
from p3p_classify.io.jsonl import BOM, INTERNAL, decode_line, dumps

__all__ = ["run", "ordered_map", "scheduler_map", "backend", "add_scheduler_argument", "add_stream_arguments", "CHUNK"]

#: lines per chunk: large enough that a chunk's overhead is small against its lines, small
#: enough to balance the load over the workers and to feed the progress bar
CHUNK = 64
#: lines per chunk on a dask cluster (a task costs about a millisecond of scheduling)
DASK_CHUNK = 512
#: chunks in flight per worker
WINDOW = 3
#: exit status of an interrupted run, per signal (128 + the signal's number, as shells report it)
INTERRUPTED = {signal.SIGINT: 130, signal.SIGTERM: 143}


class Interrupted(KeyboardInterrupt):
    """SIGTERM, raised like Ctrl-C's KeyboardInterrupt so the same clean-up runs."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def add_scheduler_argument(parser) -> None:
    """Add ``--scheduler ADDRESS`` (a dask.distributed scheduler, or ``local:K``) to an argparse parser."""
    has_workers = any("--workers" in action.option_strings for action in parser._actions)
    parser.add_argument("--scheduler", metavar="ADDRESS", default=None,
                        help="run on a dask.distributed cluster: the scheduler's address (tcp://host:8786), or "
                             "local:K for a LocalCluster of K processes (needs the dask extra); the output is "
                             "the same bytes as a local run" + ("; --workers is then not used" if has_workers else ""))


def add_stream_arguments(parser) -> None:
    """Add ``--scheduler`` and ``--resume`` to a line runner's argparse parser (``batch``, ``pose-batch``)."""
    add_scheduler_argument(parser)
    parser.add_argument("--resume", action="store_true",
                        help="with -o FILE: keep the lines already in FILE (after checking that they answer this "
                             "input with these options) and append the rest; the file ends as an uninterrupted "
                             "run would have written it")


# ---- backends: where the chunks run ----------------------------------------------------------------

def _ignore_interrupt():
    """Pool workers leave Ctrl-C to the parent, which stops them (no traceback from each worker)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


class _InProcess:
    """Every chunk in this process, when it is submitted."""
    window = 1
    chunk = CHUNK
    died: tuple = ()
    shared_fate = False

    def submit(self, fn, arg) -> Future:
        future = Future()
        future.set_result(fn(arg))
        return future

    def close(self, cancel: bool = False) -> None:
        pass

    def kill(self) -> None:
        pass


class _Processes:
    """K worker processes forked from this (warm) process; a dead worker breaks the whole pool,
    so ``restart`` makes a new one."""
    chunk = CHUNK
    shared_fate = True              # a dead worker fails every chunk in flight

    def __init__(self, workers: int, warm):
        from concurrent.futures.process import BrokenProcessPool
        self.died = (BrokenProcessPool,)
        self.workers, self.window = workers, WINDOW * workers
        warm()                      # compile and cache now, so forked workers start warm
        self._start()

    def _start(self) -> None:
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor
        try:
            context = mp.get_context("fork")
        except ValueError:          # no fork (Windows): workers import the package themselves
            context = None
        self.pool = ProcessPoolExecutor(self.workers, mp_context=context, initializer=_ignore_interrupt)

    def submit(self, fn, arg) -> Future:
        return self.pool.submit(fn, arg)

    def restart(self) -> None:
        self.pool.shutdown(wait=False, cancel_futures=True)
        self._start()

    def close(self, cancel: bool = False) -> None:
        # on an interrupt: drop the queued chunks, let each worker finish the one it is on
        self.pool.shutdown(wait=True, cancel_futures=cancel)

    def kill(self) -> None:
        """Stop the workers at once (a second Ctrl-C while they finish their chunks).  concurrent.futures
        has no public call for it before Python 3.14 (terminate_workers); the pool then shuts down as broken."""
        for process in list((getattr(self.pool, "_processes", None) or {}).values()):
            process.terminate()


class _Dask:
    """A dask.distributed cluster: an existing scheduler, or a LocalCluster (``local:K``)."""
    chunk = DASK_CHUNK
    shared_fate = False             # the scheduler reschedules what a dead worker held

    def __init__(self, address: str):
        try:
            import dask
            from distributed import Client, LocalCluster
            from distributed.scheduler import KilledWorker
        except ImportError:
            raise InputError("--scheduler needs dask.distributed: pip install 'p3p_classify[dask]'") from None
        self.died = (KilledWorker,)
        self.cluster = None
        if address.startswith("local:"):
            try:
                k = int(address[len("local:"):])
            except ValueError:
                k = 0
            if k < 1:
                raise InputError(f"--scheduler local:K needs a number of workers K >= 1, got {address!r}")
            # a chunk whose worker dies is retried once, then given up (the rule)
            dask.config.set({"distributed.scheduler.allowed-failures": 1})
            self.cluster = LocalCluster(n_workers=k, threads_per_worker=1, processes=True,
                                        dashboard_address=None, silence_logs=logging.ERROR)
            self.client = Client(self.cluster)
        else:
            try:
                self.client = Client(address, timeout="20s")
            except OSError as e:
                raise InputError(f"--scheduler {address}: cannot reach the dask scheduler: {e}") from None
        threads = sum(self.client.nthreads().values()) or 1
        self.window = max(4, WINDOW * threads)

    def submit(self, fn, arg):
        return self.client.submit(fn, arg, pure=False)

    def close(self, cancel: bool = False) -> None:
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()

    def kill(self) -> None:
        pass                        # closing the client stops its work; a cluster's workers are not ours


def backend(scheduler: str | None = None, workers: int = 1, warm=lambda: None):
    """Where chunks run: a dask cluster (``scheduler``), ``workers`` processes, or this process."""
    if scheduler:
        return _Dask(scheduler)
    if workers > 1:
        return _Processes(workers, warm)
    return _InProcess()


def _stream(where, fn, jobs, lost):
    """``fn(job)`` for each job, in order, with at most ``where.window`` in flight.

    When a worker dies, every job it took down runs again alone; ``lost(job, error)`` answers a job
    that fails again (a process pool) or that the cluster gave up on (dask)."""
    jobs = iter(jobs)
    pending: deque = deque()

    def refill():
        while len(pending) < where.window:
            job = next(jobs, None)
            if job is None:
                return
            pending.append((job, where.submit(fn, job)))

    refill()
    while pending:
        job, future = pending.popleft()
        try:
            result = future.result()
        except where.died as e:
            if not where.shared_fate:
                yield lost(job, e)
                refill()
                continue
            stale = [(job, future)] + list(pending)
            pending.clear()
            where.restart()
            for j, f in stale:
                if f.done() and not f.cancelled() and f.exception() is None:
                    yield f.result()
                    continue
                try:
                    yield where.submit(fn, j).result()        # alone in the new pool
                except where.died as again:
                    where.restart()
                    yield lost(j, again)
            refill()
            continue
        yield result
        refill()


def ordered_map(fn, items, scheduler: str | None = None, workers: int = 1, warm=lambda: None):
    """``map(fn, items)`` on :func:`backend`, in order, lazily, with a bounded number in flight.

    ``fn`` must be picklable (a module-level function) when it runs elsewhere; a dead worker
    raises :class:`~p3p_classify.errors.InternalError` (``fn`` has no error value to put instead).
    """
    def lost(item, error):
        raise InternalError(f"a worker process died twice on one item: {error}")
    where = backend(scheduler, workers, warm)
    try:
        yield from _stream(where, fn, items, lost)
    except BaseException:
        where.close(cancel=True)
        raise
    where.close()


def scheduler_map(scheduler: str | None):
    """For a command's ``--scheduler``: None (run as the command does) or an ordered ``map(fn, items)``
    on that dask cluster (a library function that takes a ``mapper`` uses it in place of its pool)."""
    if not scheduler:
        return None
    return lambda fn, items: ordered_map(fn, items, scheduler=scheduler)


# ---- the line runner -----------------------------------------------------------------------------

def _run_chunk(job):
    """Worker: ``(fn, extra, start, lines)`` -> (the chunk's output lines as one text, ``\n`` after
    each; the error messages of its failed lines).  One string and a short list travel back, not
    an object per line.  ``fn`` gives an output object, or the line's JSON text already written
    (a ``str``: a line without error, see :mod:`p3p_classify.io.lane`)."""
    fn, extra, _start, lines = job
    texts, errors = [], []
    for ln in lines:
        d = fn(ln, *extra)
        if type(d) is str:               # the line's JSON text, written already (the fast lane; no error)
            texts.append(d)
            continue
        try:
            text = dumps(d)
        except (TypeError, ValueError, RecursionError) as e:       # a bug: still one line for this input line
            d = {"error": describe(e)}
            text = dumps(d)
        texts.append(text)
        if d.get("error") is not None:
            errors.append(d["error"])
    texts.append("")
    return "\n".join(texts), errors


def _dead_chunk(job, error):
    """The output of a chunk whose worker died twice: one error line per input line."""
    _fn, _extra, start, lines = job
    message = describe(InternalError(f"the worker process died on lines {start + 1}-{start + len(lines)} "
                                     f"twice (it was retried once): {type(error).__name__}"))
    return (dumps({"error": message}) + "\n") * len(lines), [message] * len(lines)


def _input_lines(src):
    """The lines of a binary stream, read lazily: a UTF-8 byte order mark before the first is
    skipped; lines end at ``\\n`` (a ``\\r`` before it is dropped), nowhere else; each is decoded
    on its own (:func:`p3p_classify.io.jsonl.decode_line`), so one bad line cannot stop the batch."""
    first = True
    for raw in src:
        if first:
            first = False
            if raw.startswith(BOM):
                raw = raw[len(BOM):]
        if raw.endswith(b"\n"):
            raw = raw[:-1]
        if raw.endswith(b"\r"):
            raw = raw[:-1]
        yield decode_line(raw)


def _chunks(lines, size: int, fn, extra, start: int):
    chunk = []
    for ln in lines:
        chunk.append(ln)
        if len(chunk) == size:
            yield (fn, extra, start, chunk)
            start, chunk = start + size, []
    if chunk:
        yield (fn, extra, start, chunk)


def _count_lines(path: str) -> int | None:
    """The number of lines of a regular file (for the progress bar), or None (a pipe)."""
    try:
        if not stat.S_ISREG(os.stat(path).st_mode):
            return None
        n, last = 0, b"\n"
        with open(path, "rb") as fh:
            while block := fh.read(1 << 20):
                n += block.count(b"\n")
                last = block[-1:]
        return n + (last != b"\n")
    except OSError:
        return None


def _progress(done: int, total: int | None, width: int = 30, unit: str = "lines") -> None:
    if total is None:
        print(f"\r{done} {unit}", end="", file=sys.stderr, flush=True)
        return
    filled = width * done // max(total, 1)
    print(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} {unit}", end="", file=sys.stderr, flush=True)


class ResumeMismatch(InputError):
    """``--resume`` on an output that does not answer this input with these options."""


def _written(path: str):
    """(complete lines, their byte length, first line, last line) of an earlier run's output."""
    n, size, first, last = 0, 0, None, None
    with open(path, "rb") as fh:
        for raw in fh:
            if not raw.endswith(b"\n"):
                break                      # a partial line: a killed run
            n, size = n + 1, size + len(raw)
            if first is None:
                first = raw
            last = raw
    return n, size, first, last


def _resume(path: str, lines, fn, extra) -> int:
    """Check the lines already in ``path`` against the input (see the module docstring), cut a
    partial last line, skip the answered input lines in ``lines``; return how many there were."""
    try:
        n, size, first, last = _written(path)
    except FileNotFoundError:
        return 0
    for i in range(n):
        line = next(lines, None)
        if line is None:
            raise ResumeMismatch(f"--resume: {path} has {n} lines but the input only {i}: not its output")
        if i in (0, n - 1):
            text, _errors = _run_chunk((fn, extra, i, [line]))
            if text.encode("utf-8") != (first if i == 0 else last):
                raise ResumeMismatch(f"--resume: line {i + 1} of {path} is not what this input and these options "
                                     "give: a different input or different options; the file is left as it is")
    os.truncate(path, size)
    return n


def _open_output(ns, resume: bool):
    if ns.output == "-":
        return sys.stdout
    return open(ns.output, "a" if resume else "w", encoding="utf-8", newline="\n")


def _close(dst) -> None:
    if dst is not sys.stdout:
        try:
            dst.close()
        except OSError:
            pass


class _Signals:
    """Ctrl-C and SIGTERM during a run: the first raises (KeyboardInterrupt, or :class:`Interrupted` for
    SIGTERM) so that the clean-up runs; any later one raises nothing -- an exception inside the clean-up (the
    pool's shutdown) would leave it half closed and the parent waiting on a worker for ever -- and kills the
    workers instead, so that the clean-up and the summary line finish at once."""

    def __init__(self):
        self.where = None           # the backend, once there is one
        self.first = None           # the first signal's number
        try:
            self.saved = [(s, signal.signal(s, self._handle)) for s in (signal.SIGINT, signal.SIGTERM)]
        except ValueError:          # not the main thread: the signals keep their meaning
            self.saved = []

    def _handle(self, signum, _frame):
        if self.first is None:
            self.first = signum
            raise KeyboardInterrupt() if signum == signal.SIGINT else Interrupted(signum)
        if self.where is not None:
            self.where.kill()

    def restore(self) -> None:
        for s, handler in self.saved:
            signal.signal(s, handler)


def run(ns, fn, extra: tuple, label: str, warm=lambda: None) -> int:
    """Apply ``fn(line, *extra)`` to every line of ``ns.input``; write one line each to ``ns.output``.

    ``ns`` also gives ``workers``, ``progress``, ``scheduler`` and ``resume`` (each optional).  Exit
    status 0 when every line was answered (some may carry errors); 1 when the input cannot be read
    or the output cannot be written; 2 when ``--resume`` finds an output that is not this input's;
    143 after SIGTERM.  Ctrl-C (KeyboardInterrupt, exit status 130 in the command line) and a closed
    standard output (BrokenPipeError) reach the caller; either way the workers are stopped first and
    the lines written so far are complete.
    """
    resume = getattr(ns, "resume", False)
    if resume and ns.output == "-":
        raise InputError("--resume needs the output file (-o FILE): it appends to what is there")
    try:
        src = sys.stdin.buffer if ns.input == "-" else open(ns.input, "rb")
    except OSError as e:
        print(f"error: cannot read {ns.input}: {e.strerror or e}", file=sys.stderr)
        return 1
    progress = getattr(ns, "progress", "auto")
    show = progress == "always" or (progress == "auto" and sys.stderr.isatty())
    total = _count_lines(ns.input) if show and ns.input != "-" else None
    lines = _input_lines(src)
    signals = _Signals()
    where = dst = None
    skipped = errors = internal = done = 0
    try:
        try:
            if resume:
                skipped = _resume(ns.output, lines, fn, extra)
            dst = _open_output(ns, resume)
        except ResumeMismatch:
            raise
        except OSError as e:
            print(f"error: cannot write {ns.output}: {e.strerror or e}", file=sys.stderr)
            return 1
        where = signals.where = backend(getattr(ns, "scheduler", None), getattr(ns, "workers", 1), warm)
        done = skipped
        jobs = _chunks(lines, where.chunk, fn, extra, skipped)
        for text, failed in _stream(where, _run_chunk, jobs, _dead_chunk):
            dst.write(text)                   # whole lines, one write per chunk
            done += text.count("\n")
            errors += len(failed)
            internal += sum(e.startswith(INTERNAL) for e in failed)
            if show:
                _progress(done, total)
        if dst is not sys.stdout:
            dst.close()                   # the final flush: a full disk shows here
    except BaseException as e:
        signals.first = signals.first or -1     # from here on a signal only stops the workers
        if where is not None:
            where.close(cancel=True)
            where = None
        if show:
            print(file=sys.stderr)
        if dst is not None:
            _close(dst)                   # keep the (complete) lines written so far
            if isinstance(e, KeyboardInterrupt) and dst is not sys.stdout:
                # the lines on disk: an interrupt between a chunk's write and its count misses that chunk
                done = _count_lines(ns.output) or done
        if isinstance(e, OSError) and not isinstance(e, BrokenPipeError):
            if dst is sys.stdout:
                raise OSError(e.errno, f"cannot write to standard output: {e.strerror}") from None
            if dst is None:
                print(f"error: cannot read {ns.input}: {e.strerror or e}", file=sys.stderr)
            else:
                print(f"error: cannot write {ns.output}: {e.strerror or e}", file=sys.stderr)
            return 1
        if isinstance(e, KeyboardInterrupt):
            signum = e.signum if isinstance(e, Interrupted) else signal.SIGINT
            of = f" of {total}" if total is not None else ""
            again = "; rerun with --resume to finish" if ns.output != "-" else ""
            print(f"{label}: interrupted after {done}{of} lines ({signal.Signals(signum).name}){again}",
                  file=sys.stderr, flush=True)
            if signum == signal.SIGINT:
                raise                     # the command line says "interrupted" and exits 130, as for any command
            return INTERRUPTED[signum]
        raise
    finally:
        signals.restore()
        if where is not None:
            where.close()
        if src is not sys.stdin.buffer:
            src.close()
    if show:
        print(file=sys.stderr)
    bugs = f" ({internal} internal: a bug, please report)" if internal else ""
    new = done - skipped
    kept = f" ({skipped} already in {ns.output}, {new} new)" if resume else ""
    print(f"{label}: {done} lines{kept}, {new - errors} {'new ' if resume else ''}solved, {errors} with errors{bugs}",
          file=sys.stderr)
    return 0
