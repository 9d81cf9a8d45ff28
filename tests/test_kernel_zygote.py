"""Kernels forked from a zygote (tools/kernel_zygote.py) behave as kernels started as processes.

Each property a notebook could see is compared with a kernel started the usual way, on the same
notebook: working directory, ``sys.path``, environment, ``__name__``, ``sys.argv``, a figure's
PNG bytes. The kernel's life is checked through jupyter_client itself (interrupt, shutdown, exit
code, a file left open flushed at exit, the server's death), and every way out to a started
kernel (another environment, another directory, a warm-up that leaves a thread) is exercised.
"""

from __future__ import annotations

import asyncio
import json
import os
import time
from pathlib import Path

import nbformat
import papermill as pm
import pytest

from tools.build_book import ipc_kernel_manager, kernel_zygote

PROBE = """
import json, os, sys
print(json.dumps({
    "pid": os.getpid(), "ppid": os.getppid(), "cwd": os.getcwd(), "path0": sys.path[0],
    "probe": os.environ.get("ZYGOTE_PROBE"), "name": __name__, "argv0": sys.argv[0],
    "numpy_loaded": "numpy" in sys.modules, "stdin": sys.stdin.read(),
    "draws": [__import__("random").random(), __import__("numpy").random.random()],
}))
"""
FIGURE = """
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(3, 2))
ax.plot([0, 1, 2], [1, 0, 2])
"""
MODULES = ("ipykernel.kernelapp", "numpy.random", "matplotlib.pyplot")


def notebook(path: Path, *cells: str) -> Path:
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(c) for c in cells]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    nbformat.write(nb, path)
    return path


def run(path: Path, cwd: Path) -> list[dict]:
    """Execute with papermill (the builder's kernel manager); every output of every cell."""
    out = path.with_suffix(".out.ipynb")
    pm.execute_notebook(
        str(path),
        str(out),
        cwd=str(cwd),
        kernel_name="python3",
        progress_bar=False,
        kernel_manager_class=ipc_kernel_manager(),
    )
    return [o for c in nbformat.read(out, as_version=4).cells for o in c.get("outputs", [])]


def probe(path: Path, cwd: Path) -> dict:
    return json.loads(run(path, cwd)[0]["text"])


@pytest.fixture(scope="module")
def zygote(tmp_path_factory):
    """A zygote of its own, in a folder of its own (this worker's notebook runs keep theirs)."""
    folder = tmp_path_factory.mktemp("zygote")
    os.environ["ZYGOTE_PROBE"] = "inherited"
    z = kernel_zygote.Zygote(folder, modules=MODULES, warmup="")
    yield z
    z.close()
    del os.environ["ZYGOTE_PROBE"]


@pytest.fixture
def use(zygote, monkeypatch):
    monkeypatch.setattr(kernel_zygote, "_current", zygote)
    return zygote


def test_forked_kernel_sees_what_a_started_kernel_sees(use, monkeypatch):
    folder = Path(use.cwd)
    nb = notebook(folder / "probe.ipynb", PROBE)
    forked, again = probe(nb, folder), probe(nb, folder)
    monkeypatch.setattr(kernel_zygote, "_current", None)
    started = probe(nb, folder)
    # each kernel its own random state (Python's and numpy's global generators), not the server's
    assert all(a != b for a, b in zip(forked["draws"], again["draws"], strict=True))
    assert forked["ppid"] == use.proc.pid  # forked by the server, not started by us
    assert started["ppid"] == os.getpid()
    assert forked["numpy_loaded"] and not started["numpy_loaded"]
    same = {k: v for k, v in started.items() if k not in ("pid", "ppid", "numpy_loaded", "draws")}
    assert {k: forked[k] for k in same} == same
    assert same["cwd"] == str(folder) and same["probe"] == "inherited" and same["stdin"] == ""


def test_forked_kernel_draws_the_same_figure(use, monkeypatch):
    folder = Path(use.cwd)
    nb = notebook(folder / "figure.ipynb", FIGURE)
    forked = [o["data"]["image/png"] for o in run(nb, folder) if "image/png" in o.get("data", {})]
    monkeypatch.setattr(kernel_zygote, "_current", None)
    started = [o["data"]["image/png"] for o in run(nb, folder) if "image/png" in o.get("data", {})]
    assert len(forked) == 1 and forked == started  # captured by the inline backend, same bytes


def test_another_environment_or_folder_gets_a_started_kernel(use, monkeypatch, tmp_path):
    folder = Path(use.cwd)
    nb = notebook(folder / "probe_env.ipynb", PROBE)
    monkeypatch.setenv("ZYGOTE_PROBE", "changed")
    cmd = [kernel_zygote.sys.executable, "-m", "ipykernel_launcher", "-f", "x.json"]
    assert "ZYGOTE_PROBE" in use.refusal(cmd, dict(os.environ), folder)
    seen = probe(nb, folder)
    assert seen["ppid"] == os.getpid() and seen["probe"] == "changed"
    monkeypatch.setenv("ZYGOTE_PROBE", "inherited")
    assert "working directory" in use.refusal(cmd, dict(os.environ), tmp_path)
    assert use.refusal(cmd, dict(os.environ), folder) is None


def test_interrupt_exit_code_flush_and_cpu(use):
    folder = Path(use.cwd)
    kept = folder / "left_open.txt"

    async def life():
        km = ipc_kernel_manager()(kernel_name="python3")
        await km.start_kernel(cwd=str(folder))
        kc = km.client()
        kc.start_channels()
        try:
            await kc.wait_for_ready(timeout=60)
            process = km.provisioner.process
            assert isinstance(process, kernel_zygote.ForkedKernel)
            kc.execute(
                "import time\nt = time.process_time()\nwhile time.process_time() - t < 0.5: pass"
            )
            assert (await kc.get_shell_msg(timeout=60))["content"]["status"] == "ok"
            # stop_on_error=False: the kernel would otherwise abort the next request if it came
            # within its abort window after the interrupt's error (a race, seen in CI)
            kc.execute("time.sleep(60)", stop_on_error=False)
            await asyncio.sleep(1.0)
            await km.interrupt_kernel()
            reply = await kc.get_shell_msg(timeout=30)
            assert reply["content"]["status"] == "error"
            assert reply["content"]["ename"] == "KeyboardInterrupt"
            kc.execute(f"fh = open({str(kept)!r}, 'w')\nfh.write('flushed at exit')")
            assert (await kc.get_shell_msg(timeout=30))["content"]["status"] == "ok"
        finally:
            kc.stop_channels()
        cpu0 = kernel_zygote.reaped_cpu()
        await km.shutdown_kernel()
        return process, kernel_zygote.reaped_cpu() - cpu0

    process, cpu = asyncio.run(life())
    assert process.returncode == 0
    assert kept.read_text() == "flushed at exit"  # released and flushed, as at an interpreter exit
    assert cpu >= 0.5  # the busy loop's CPU, reported by the server that reaped it


def test_closing_the_zygote_ends_its_kernels(tmp_path, monkeypatch):
    z = kernel_zygote.Zygote(tmp_path, modules=("ipykernel.kernelapp",), warmup="")
    monkeypatch.setattr(kernel_zygote, "_current", z)

    async def start():
        km = ipc_kernel_manager()(kernel_name="python3")
        await km.start_kernel(cwd=str(tmp_path))
        return km

    km = asyncio.run(start())
    pid = km.provisioner.process.pid
    z.close()
    end = time.monotonic() + 20
    while time.monotonic() < end:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            break
        time.sleep(0.1)
    else:
        pytest.fail(f"kernel {pid} still runs after its zygote closed")
    asyncio.run(km.cleanup_resources())


def test_a_warmup_that_leaves_a_thread_is_refused(tmp_path):
    warmup = "import threading, time\nthreading.Thread(target=time.sleep, args=(30,), daemon=True).start()"
    z = kernel_zygote.Zygote(tmp_path, modules=(), warmup=warmup)
    try:
        cmd = [kernel_zygote.sys.executable, "-m", "ipykernel_launcher", "-f", "x.json"]
        reason = z.refusal(cmd, dict(os.environ), tmp_path)
        assert reason is not None and "started threads" in reason
    finally:
        z.close()
