"""Starting and stopping ``python -m llama_cpp.server`` (llama-cpp-python's own
OpenAI-compatible server) on 127.0.0.1, for tests, benchmarks and local trials.

The server is a child process with its own PID; :meth:`LlamaServer.stop` ends it by that PID
(SIGTERM, then SIGKILL), and the class is a context manager. It needs llama-cpp-python's
``[server]`` extra (uvicorn, fastapi, sse-starlette, starlette-context, pydantic-settings).

Contents: :class:`LlamaServer`, :func:`free_port`.

Example:
    >>> LlamaServer("model.gguf", port=8000).command[1:4]
    ['-m', 'llama_cpp.server', '--model']
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path
from types import TracebackType

from safe_llm_gym.agents.llm.backend import BackendError

__all__ = ["LlamaServer", "free_port"]


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class LlamaServer:
    """``python -m llama_cpp.server --model MODEL --host 127.0.0.1 --port PORT --model_alias
    ALIAS ...`` as a child process.

    :param model_path: the GGUF file.
    :param port: the port; default: a free one.
    :param alias: the model name clients send (``--model_alias``).
    :param n_ctx: context window (``--n_ctx``).
    :param n_threads: CPU threads (``--n_threads``).
    :param seed: sampler seed (``--seed``).
    :param log_path: where the server's output goes; default: discarded.
    :param extra_args: more command-line arguments (``["--chat_format", "gemma"]``).
    """

    def __init__(
        self,
        model_path: str | Path,
        port: int | None = None,
        alias: str = "gemma",
        n_ctx: int = 2048,
        n_threads: int = 1,
        seed: int = 0,
        log_path: str | Path | None = None,
        extra_args: tuple[str, ...] = (),
    ) -> None:
        self.port = int(port) if port is not None else free_port()
        self.alias = alias
        self.url = f"http://127.0.0.1:{self.port}/v1"
        self.log_path = None if log_path is None else Path(log_path)
        self.command = [
            sys.executable, "-m", "llama_cpp.server",
            "--model", str(model_path),
            "--host", "127.0.0.1", "--port", str(self.port),
            "--model_alias", alias,
            "--n_ctx", str(n_ctx), "--n_threads", str(n_threads), "--seed", str(seed),
            *extra_args,
        ]  # fmt: skip
        self.process: subprocess.Popen[bytes] | None = None

    @property
    def pid(self) -> int | None:
        """The server's PID while it runs."""
        return None if self.process is None else self.process.pid

    def start(self, ready_timeout: float = 300.0) -> LlamaServer:
        """Start the server and wait until ``GET /v1/models`` answers.

        :param ready_timeout: seconds to wait for the model to load (a busy machine is slow).
        :raises BackendError: the server exited, or did not answer in time (with the end of
            its log when there is one).
        """
        if self.log_path is None:
            self.process = subprocess.Popen(
                self.command, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT
            )
        else:
            with self.log_path.open("wb") as out:  # the child keeps its own copy
                self.process = subprocess.Popen(self.command, stdout=out, stderr=subprocess.STDOUT)
        deadline = time.monotonic() + ready_timeout
        while True:
            code = self.process.poll()
            if code is not None:
                self.process = None
                raise BackendError(
                    f"python -m llama_cpp.server exited with status {code}{self._log_tail()}; "
                    "is llama-cpp-python installed with its [server] extra?"
                )
            try:
                with urllib.request.urlopen(f"{self.url}/models", timeout=5) as reply:
                    if reply.status == 200:
                        return self
            except (urllib.error.URLError, OSError):
                pass
            if time.monotonic() > deadline:
                self.stop()
                raise BackendError(
                    f"python -m llama_cpp.server did not answer on {self.url} within "
                    f"{ready_timeout:g} s{self._log_tail()}"
                )
            time.sleep(0.5)

    def stop(self, grace: float = 20.0) -> None:
        """Stop the server by its PID: SIGTERM, then SIGKILL after ``grace`` seconds."""
        process, self.process = self.process, None
        if process is None or process.poll() is not None:
            return
        os.kill(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=grace)
        except subprocess.TimeoutExpired:
            os.kill(process.pid, signal.SIGKILL)
            process.wait(timeout=grace)

    def _log_tail(self) -> str:
        if self.log_path is None or not self.log_path.exists():
            return ""
        return "; its log ends: " + self.log_path.read_text(errors="replace")[-1500:]

    def __enter__(self) -> LlamaServer:
        return self.start()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.stop()
