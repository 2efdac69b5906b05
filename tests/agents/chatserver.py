"""A real OpenAI-compatible HTTP server on 127.0.0.1 with scripted answers (for tests).

It answers ``POST /v1/chat/completions`` with a chat completion and ``POST /v1/completions``
with a text completion whose text is the scripted content.
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any


@dataclass
class Reply:
    """One scripted reply: a chat answer ``content``, or an HTTP ``status`` / a ``raw`` body."""

    content: str | None = None
    status: int = 200
    raw: bytes | None = None
    delay: float = 0.0
    headers: dict[str, str] = field(default_factory=dict)


@dataclass
class ScriptedServer:
    """The server's state: the script (a list or a function of the request) and the log."""

    url: str
    script: list[Reply] = field(default_factory=list)
    responder: Callable[[dict[str, Any]], Reply] | None = None
    requests: list[dict[str, Any]] = field(default_factory=list)
    paths: list[str] = field(default_factory=list)

    def next_reply(self, body: dict[str, Any], path: str = "/v1/chat/completions") -> Reply:
        self.requests.append(body)
        self.paths.append(path)
        if self.responder is not None:
            return self.responder(body)
        if not self.script:
            return Reply(status=500, raw=b'{"error": "script exhausted"}')
        return self.script.pop(0)


def _completion(content: str, model: str, chat: bool = True) -> bytes:
    choice: dict[str, Any] = {"index": 0, "finish_reason": "stop"}
    if chat:
        choice["message"] = {"role": "assistant", "content": content}
    else:
        choice["text"] = content
    return json.dumps(
        {
            "id": "chatcmpl-test" if chat else "cmpl-test",
            "object": "chat.completion" if chat else "text_completion",
            "created": int(time.time()),
            "model": model,
            "choices": [choice],
            "usage": {"prompt_tokens": 11, "completion_tokens": 3, "total_tokens": 14},
        }
    ).encode()


def serve() -> tuple[ScriptedServer, Callable[[], None]]:
    """Start a server; return its state and a function that stops it."""
    state: dict[str, ScriptedServer] = {}

    class Handler(BaseHTTPRequestHandler):
        def log_message(self, *args: Any) -> None:
            pass

        def do_POST(self) -> None:
            length = int(self.headers.get("content-length", 0))
            body = json.loads(self.rfile.read(length) or b"{}")
            if not self.path.endswith("/completions"):
                self.send_response(404)
                self.end_headers()
                return
            chat = self.path.endswith("/chat/completions")
            reply = state["server"].next_reply(body, self.path)
            if reply.delay:
                time.sleep(reply.delay)
            payload = (
                reply.raw
                if reply.raw is not None
                else _completion(reply.content or "", str(body.get("model")), chat)
            )
            try:
                self.send_response(reply.status)
                self.send_header("content-type", "application/json")
                self.send_header("content-length", str(len(payload)))
                for k, v in reply.headers.items():
                    self.send_header(k, v)
                self.end_headers()
                self.wfile.write(payload)
            except (BrokenPipeError, ConnectionResetError):
                pass

    httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    httpd.daemon_threads = True
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    server = ScriptedServer(url=f"http://127.0.0.1:{httpd.server_address[1]}/v1")
    state["server"] = server

    def stop() -> None:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=5)

    return server, stop
