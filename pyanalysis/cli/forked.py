"""A tool's flight in a forked process while the tool imports what its tables need.

The main job's wall time is its critical path: the flight (JSBSim and numpy only) and
the import of pandas and the report modules (about 0.3 s, more than the flight's
JSBSim steps) need not wait for each other. :func:`start` forks a process that runs the
flight and sends its result back pickled; the parent imports meanwhile and collects it
with the returned callable. Where ``fork`` is not available (Windows; macOS's default
``spawn`` would re-import everything), the flight runs in the calling process, as before.
"""

from __future__ import annotations

import multiprocessing

from ..errors import ModelError

__all__ = ["start", "stop_all"]

_LIVE: list = []
"""The cancel callables of the children not yet collected (:func:`stop_all`)."""


def stop_all() -> None:
    """Stop every child not yet collected: a failed or interrupted run calls this before its
    partial folder is removed (:class:`pyanalysis.cli.staged`), so that no child writes there
    afterwards, whatever moment the interrupt came at."""
    while _LIVE:
        _LIVE.pop()()


def start(fn, /, **kwargs):
    """Start ``fn(**kwargs)`` in a forked process; return a callable that waits for it.

    Parameters
    ----------
    fn : callable
        Runs in the child; its arguments are not pickled (the child is a fork), its
        result and any exception it raises are.
    **kwargs
        ``fn``'s arguments.

    Returns
    -------
    callable
        Called without arguments: ``fn``'s result, or its exception raised here; its
        ``cancel()`` stops the child instead.

    Raises
    ------
    ModelError
        From the callable, if the child ended without a result (killed, say).
    """
    if "fork" not in multiprocessing.get_all_start_methods():
        result = fn(**kwargs)

        def done():
            return result
        done.cancel = lambda: None
        return done
    import gc
    gc.freeze()  # before fork, as the gc docs advise: the child's collections skip the parent's objects
    ctx = multiprocessing.get_context("fork")
    receive, send = ctx.Pipe(duplex=False)

    def child():
        import signal
        receive.close()  # the parent's end: with it closed here, a send to a parent gone fails at once
        # The parent alone answers Ctrl-C (the terminal sends it to both): it stops this child.
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
        try:
            outcome = (True, fn(**kwargs))
        except BaseException as e:  # noqa: BLE001 - every outcome goes back to the parent
            outcome = (False, e)
        try:
            send.send(outcome)
        except OSError:  # the parent is gone: no one to tell
            return
        except Exception as e:  # noqa: BLE001 - an exception that does not pickle: its message
            send.send((False, ModelError(f"{type(outcome[1]).__name__}: {outcome[1]}" if not outcome[0] else
                                         f"the flight's result could not be sent back: {e}")))

    process = ctx.Process(target=child, daemon=True)

    def wait():
        try:
            ok, value = receive.recv()
        except EOFError:
            process.join()
            raise ModelError(f"the flight's process ended without a result (exit code {process.exitcode})") from None
        finally:
            _forget()
            receive.close()
        process.join()
        if not ok:
            raise value
        return value

    def cancel():
        """Stop the child (the parent failed or was interrupted: nothing more is to be written)."""
        _forget()
        if process.is_alive():
            process.terminate()
        process.join()
        receive.close()

    def _forget():
        if cancel in _LIVE:
            _LIVE.remove(cancel)
    wait.cancel = cancel

    import signal
    # Ctrl-C held back while the child is forked and registered (it is raised, if it came, as
    # this returns): one between the fork and _LIVE would leave a child that no one stops.
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        process.start()
        _LIVE.append(cancel)
    finally:
        gc.unfreeze()  # the parent goes on (a test, say): its objects collectable again
        send.close()
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    return wait
