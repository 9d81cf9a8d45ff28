"""Notebook kernels forked from a process that has already imported what every notebook imports.

A kernel started as a new process pays, before its notebook does any work, for Python and
ipykernel, the notebooks' common imports (numpy, pandas, matplotlib, floorlib and its book
helpers) and numba's set-up and cache load of floorlib's compiled kernels. Measured on this
machine: a notebook of those imports alone costs 1.2 s of CPU in a started kernel and 0.2 s in
a forked one; the own-floor chapter 2.45 s and 0.65 s, with the same outputs, byte for byte.
The book runs 16 notebooks, the test suite more. A *zygote* pays it once: a server process
imports those modules and runs a warm-up (:data:`WARMUP`: floorlib's kernels from numba's
cache, compiled if it is empty), then forks one child per kernel. The child is a fresh
ipykernel in every respect a notebook relies on (its own process, session, working directory,
environment, connection file, random state); it finds the modules already in ``sys.modules``,
and it shares the server's string-hash seed (as under a fixed ``PYTHONHASHSEED``).

What could make a forked kernel differ from a started one, and how it is excluded:

- **The environment.** Modules read some variables when they are imported (numba's
  ``NUMBA_*``, OpenBLAS's thread count, ``MPLBACKEND``). A kernel is forked only when the
  environment it is launched with equals the server's, except for the per-launch variables
  (:data:`PER_LAUNCH`: jupyter_client's ``JPY_*``, pytest's current test); otherwise it is
  started as usual.
- **Threads.** A fork copies only the forking thread: the server refuses to serve (and every
  kernel is started as usual, with a message) if its imports or warm-up left a thread running.
- **Random state.** Python's ``random`` reseeds itself in a forked child; numpy's global
  generator does not, so the child reseeds it from the OS, as a fresh import would.
- **Working directory and ``sys.path``.** The server imports with the same ``sys.path`` a kernel
  has (``''`` first: the working directory) from the directory it was started in; a kernel asked
  for elsewhere is started as usual, so ``import floorlib`` finds the same files either way.
- **matplotlib's inline backend.** ipykernel makes it the default (``MPLBACKEND``) when the
  kernel starts, and matplotlib reads that variable when it is imported: the server sets it as
  ipykernel would before its imports. The backend hooks itself into IPython when its module is
  first imported inside a kernel; the server imports ``matplotlib.pyplot`` but never resolves
  the backend, so that happens in the child, as in a started kernel.
- **Exit.** The child runs the exit handlers (``atexit``), releases the user's objects (open
  files are flushed and closed) and flushes its streams, as an interpreter's exit does; it then
  leaves with ``os._exit``, without the interpreter's finalisation of every module (which would
  write to every page shared with the server: :func:`_leave`). Before forking, the server freezes
  its objects out of the garbage collector's reach (``gc.freeze``, as Python's documentation
  advises for a fork server), so the child's collections do not copy those pages either.
- **Orphans.** The child's ``JPY_PARENT_PID`` is the server's, so ipykernel's parent poller ends
  it if the server dies; the server kills its live kernels when its client goes away.

The kernel's CPU time is reported by the server when it reaps the child (``os.wait4``), since it
is not the caller's child: :func:`reaped_cpu` adds it up for the builder's accounting.

Use: ``start(cwd)`` once in the process that runs notebooks (the builder's workers, a test
worker); every kernel manager from :func:`build_book.ipc_kernel_manager` then forks its kernels
from it when it can. Without ``start`` nothing changes.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

# What every notebook imports (counted over the book's notebooks), plus the kernel itself.
# Not matplotlib_inline.backend_inline: importing it outside a kernel would skip its IPython hook.
MODULES = (
    "ipykernel.kernelapp",
    "IPython.display",
    "numpy",
    "pandas",
    "matplotlib.pyplot",
    "myst_nb",
    "floorlib",
    "floorlib.paper",
    "floorlib.book.checks",
    "floorlib.book.figures",
    "floorlib.book.format",
    "floorlib.book.tables",
)
# The kernels' common first use of floorlib's compiled kernels (numba's cache, or a compile when
# it is empty): paid once here, not in each notebook. Small enough to run in the calling thread.
WARMUP = """
try:
    import floorlib as fl
    floor = fl.paper_floor(variant=2)
except (ImportError, AttributeError):  # a project without the book's floorlib (the tests')
    pass
else:
    fl.transmissibility(floor, [1.0])
    fl.resonance(floor)
"""
# Set for each launch by jupyter_client, and for each test by pytest (no module reads them when
# it is imported); every other variable must equal the server's.
PER_LAUNCH = ("JPY_PARENT_PID", "JPY_SESSION_NAME", "PYTHONEXECUTABLE", "PYTEST_CURRENT_TEST")

_current: Zygote | None = None
_reaped_cpu = 0.0
_lock = threading.Lock()


class ZygoteError(RuntimeError):
    """The zygote server failed to start or answer."""


class Zygote:
    """Client of one zygote server (a child process), started in ``cwd`` with this environment.

    Parameters
    ----------
    cwd : str or Path
        Working directory of the server, and the only one it forks kernels for.
    modules : tuple of str
        Modules the server imports before it forks.
    warmup : str
        Python code the server runs after the imports (it must leave no thread running).
    """

    def __init__(self, cwd, modules: tuple[str, ...] = MODULES, warmup: str = WARMUP) -> None:
        self.cwd = str(Path(cwd).resolve())
        self.env = dict(os.environ)
        ours, theirs = socket.socketpair()
        self._sock = ours
        self._file = ours.makefile("rwb")
        self._lock = threading.Lock()
        self._ready = False
        self._failed: str | None = None
        self.setup_cpu = 0.0  # the server's CPU seconds until it was ready to fork
        self.proc = subprocess.Popen(
            [sys.executable, str(Path(__file__).resolve()), str(theirs.fileno())],
            pass_fds=(theirs.fileno(),),
            cwd=self.cwd,
            stdin=subprocess.DEVNULL,
        )
        theirs.close()
        self._file.write(json.dumps({"modules": list(modules), "warmup": warmup}).encode() + b"\n")
        self._file.flush()

    def refusal(self, cmd: list[str], env: dict, cwd) -> str | None:
        """Why a kernel launched with ``cmd``, ``env``, ``cwd`` cannot be forked (None: it can)."""
        if list(cmd[:3]) != [sys.executable, "-m", "ipykernel_launcher"]:
            return f"not this interpreter's ipykernel: {cmd[:3]}"
        if str(Path(cwd or os.getcwd()).resolve()) != self.cwd:
            return f"working directory {cwd}, the zygote's is {self.cwd}"
        keys = (set(env) | set(self.env)) - set(PER_LAUNCH)
        differ = sorted(k for k in keys if env.get(k) != self.env.get(k))
        if differ:
            return f"environment differs from the zygote's in {', '.join(differ[:5])}"
        if not self._ready and self._failed is None:
            try:
                with self._lock:
                    self._expect_ready()
            except (ZygoteError, OSError, ValueError) as exc:
                self._failed = str(exc)
                print(
                    f"kernel zygote unusable, kernels start as new processes: {exc}",
                    file=sys.stderr,
                )
        if self._failed is not None:
            return self._failed
        if self.proc.poll() is not None:
            return f"the zygote server exited ({self.proc.returncode})"
        return None

    def _ask(self, request: dict) -> dict:
        with self._lock:
            try:
                self._file.write(json.dumps(request).encode() + b"\n")
                self._file.flush()
                line = self._file.readline()
            except OSError as exc:
                raise ZygoteError(f"zygote server: {exc}") from exc
        if not line:
            raise ZygoteError(f"zygote server exited ({self.proc.wait()}) during {request['op']}")
        return json.loads(line)

    def _expect_ready(self) -> None:
        line = self._file.readline()
        answer = json.loads(line) if line else {}
        if not answer.get("ready"):
            raise ZygoteError(
                f"zygote server did not start ({answer.get('error') or self.proc.wait()})"
            )
        self.setup_cpu = float(answer.get("cpu", 0.0))
        self._ready = True

    def fork(self, cmd: list[str], env: dict, cwd) -> ForkedKernel:
        """Fork a kernel: ``cmd`` is jupyter_client's ``python -m ipykernel_launcher -f <file>``."""
        env = dict(env, JPY_PARENT_PID=str(self.proc.pid))
        answer = self._ask({"op": "fork", "argv": list(cmd[3:]), "env": env, "cwd": self.cwd})
        return ForkedKernel(self, answer["pid"])

    def status(self, pid: int) -> tuple[int, float] | None:
        """``(exit code, CPU seconds)`` of a reaped kernel, None while it runs."""
        answer = self._ask({"op": "poll", "pid": pid})
        return None if answer["code"] is None else (answer["code"], answer["cpu"])

    def close(self) -> None:
        """Stop the server; it kills the kernels still running."""
        try:
            self._file.close()
            self._sock.close()
        finally:
            self.proc.wait()


class ForkedKernel:
    """The part of :class:`subprocess.Popen` jupyter_client's local provisioner uses, for a kernel
    that is the zygote server's child, not ours."""

    stdin = stdout = stderr = None

    def __init__(self, zygote: Zygote, pid: int) -> None:
        self.zygote = zygote
        self.pid = pid
        self.returncode: int | None = None

    def poll(self) -> int | None:
        global _reaped_cpu
        if self.returncode is None:
            status = self.zygote.status(self.pid)
            if status is not None:
                self.returncode, cpu = status
                with _lock:
                    _reaped_cpu += cpu
        return self.returncode

    def wait(self, timeout: float | None = None) -> int:
        end = None if timeout is None else time.monotonic() + timeout
        while self.poll() is None:
            if end is not None and time.monotonic() > end:
                raise subprocess.TimeoutExpired(f"kernel {self.pid}", timeout)
            time.sleep(0.02)
        return self.returncode

    def send_signal(self, signum: int) -> None:
        if self.poll() is None:
            os.kill(self.pid, signum)

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)

    def terminate(self) -> None:
        self.send_signal(signal.SIGTERM)


def start(cwd) -> Zygote:
    """Start this process's zygote (kernels launched in ``cwd`` with this environment fork from
    it); returns it. Call after the environment the kernels get is set."""
    global _current
    stop()
    _current = Zygote(cwd)
    return _current


def stop() -> None:
    """Stop this process's zygote, if any."""
    global _current
    if _current is not None:
        z, _current = _current, None
        z.close()


def current() -> Zygote | None:
    """This process's zygote, or None."""
    return _current


def reaped_cpu() -> float:
    """CPU seconds of every forked kernel of this process that has exited."""
    return _reaped_cpu


def setup_cpu() -> float:
    """CPU seconds this process's zygote server took to get ready (0 until it is, or without)."""
    return 0.0 if _current is None else _current.setup_cpu


def provisioner_class():
    """A jupyter_client local provisioner that forks the kernel from this process's zygote when
    it can (:meth:`Zygote.refusal` says when not) and starts it as usual otherwise."""
    from jupyter_client.provisioning import LocalProvisioner

    class ZygoteProvisioner(LocalProvisioner):
        async def launch_kernel(self, cmd, **kwargs):
            zygote = current()
            env = kwargs.get("env") or dict(os.environ)
            why = "no zygote" if zygote is None else zygote.refusal(cmd, env, kwargs.get("cwd"))
            if why is not None:
                self.log.debug("kernel started as a new process, not forked: %s", why)
                return await super().launch_kernel(cmd, **kwargs)
            self.process = zygote.fork(cmd, env, kwargs.get("cwd"))
            self.pid = self.pgid = self.process.pid  # the child leads its own session
            self.cwd = zygote.cwd
            return self.connection_info

    return ZygoteProvisioner


# --- the server (run as a script by Zygote) ------------------------------------------------------


def _serve(fd: int) -> dict | None:
    """Import the modules and run the warm-up the client sends first, then fork a kernel per
    request. Returns only in a forked child, with its request; the server itself exits when its
    client closes the socket."""
    import gc
    import importlib

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the builder's; it closes the socket
    sock = socket.socket(fileno=fd)
    f = sock.makefile("rwb")
    sys.path[0] = ""  # as in a kernel: the working directory first (ipykernel's init_path)
    # ipykernel reads its parent's pid when it is imported: the kernels' parent is this server
    os.environ["JPY_PARENT_PID"] = str(os.getpid())
    # ipykernel makes the inline backend the default before any cell runs (init_gui_pylab),
    # so matplotlib, imported here before the kernel exists, must find it already
    if not os.environ.get("MPLBACKEND"):
        os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
    try:
        setup = json.loads(f.readline())
        for name in setup["modules"]:
            try:
                importlib.import_module(name)
            except ModuleNotFoundError as exc:  # a project without it: its kernels import less
                if not name.startswith(str(exc.name)):
                    raise
        exec(compile(setup["warmup"], "<zygote warm-up>", "exec"), {})  # noqa: S102
        if threading.active_count() > 1:  # fork copies only this thread: the others would be gone
            names = [t.name for t in threading.enumerate() if t is not threading.current_thread()]
            raise ZygoteError(f"the imports or the warm-up started threads {names}")
    except BaseException as exc:  # noqa: BLE001 (reported to the client, which falls back)
        f.write(json.dumps({"error": f"{type(exc).__name__}: {exc}"}).encode() + b"\n")
        f.flush()
        return None
    gc.freeze()  # the imported modules' objects: the children's collections leave them alone
    f.write(json.dumps({"ready": True, "cpu": time.process_time()}).encode() + b"\n")
    f.flush()
    done: dict[int, tuple[int, float]] = {}
    alive: set[int] = set()
    while True:
        try:
            line = f.readline()
        except OSError:  # the client went away
            line = b""
        if not line:
            break
        while alive:  # reap every kernel that has exited
            try:
                pid, status, usage = os.wait4(-1, os.WNOHANG)
            except ChildProcessError:
                break
            if pid == 0:
                break
            alive.discard(pid)
            done[pid] = (os.waitstatus_to_exitcode(status), usage.ru_utime + usage.ru_stime)
        request = json.loads(line)
        if request["op"] == "fork":
            pid = os.fork()
            if pid == 0:
                gc.freeze()  # this loop's few objects too
                f.close()
                sock.close()
                return request
            alive.add(pid)
            answer = {"pid": pid}
        else:
            code, cpu = done.pop(request["pid"], (None, 0.0))
            answer = {"code": code, "cpu": cpu}
        f.write(json.dumps(answer).encode() + b"\n")
        f.flush()
    for pid in alive:  # the client is gone: so are its kernels
        try:
            os.killpg(pid, signal.SIGKILL)
        except OSError:
            pass
    return None


def _become_kernel(request: dict) -> None:
    """In the forked child: become ``python -m ipykernel_launcher <argv>`` in its own session."""
    os.setsid()  # as jupyter_client's launcher (start_new_session): signals reach its group
    signal.signal(signal.SIGINT, signal.default_int_handler)
    null = os.open(os.devnull, os.O_RDONLY)
    os.dup2(null, 0)
    os.close(null)
    os.chdir(request["cwd"])
    os.environ.clear()
    os.environ.update(request["env"])
    legacy = sys.modules.get("numpy.random")
    if legacy is not None:  # numpy's global generator: fresh entropy, as in a new process
        legacy.seed()
    import ipykernel_launcher

    sys.argv = [ipykernel_launcher.__file__, *request["argv"]]
    if sys.path and sys.path[0] == "":  # as ipykernel_launcher; the kernel puts it back
        del sys.path[0]
    from ipykernel import kernelapp

    code = 0
    try:
        kernelapp.launch_new_instance()
    except SystemExit as stop:
        code = stop.code if isinstance(stop.code, int) else 1
    finally:
        _leave(code)


def _leave(code: int) -> None:
    """End the forked kernel: the exit handlers, the user's objects released (their files closed
    and flushed), the standard streams flushed, then ``os._exit``. The interpreter's own
    finalisation would also release every module's objects, all inherited from the server:
    writing their reference counts copies every page the fork shared (about 0.5 s of CPU)."""
    import atexit

    try:
        atexit._run_exitfuncs()
        from IPython import get_ipython

        shell = get_ipython()
        if shell is not None:
            shell.user_ns.clear()
        sys.stdout.flush()
        sys.stderr.flush()
    finally:
        os._exit(code)


if __name__ == "__main__":
    _request = _serve(int(sys.argv[1]))
    if _request is not None:
        _become_kernel(_request)
