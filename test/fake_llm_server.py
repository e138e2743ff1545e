"""A fake LLM HTTP server on 127.0.0.1 for the backend and node tests (no real network).

Each POST takes the next queued answer: a JSON payload with a status, raw bytes with a
content type (a body that is not JSON), or a hang (no answer until `close`). An empty queue
answers with `default` (HTTP 500 unless set). Every request is recorded.
"""

from __future__ import annotations

from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
import json
import socket
import threading
from typing import Any, Dict, List, Optional, Tuple

HANG = 'hang'


class FakeServer:
    """Answer each POST with the next queued (status, body, content type, delay)."""

    def __init__(self) -> None:
        self.queue: List[Tuple[int, Any, str, float]] = []
        self.default: Optional[Tuple[int, Any, str, float]] = None
        self.requests: List[Tuple[str, Dict[str, str], Any]] = []
        self.released = threading.Event()
        self.arrived = threading.Condition()
        fake = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:
                length = int(self.headers.get('Content-Length', 0))
                body = json.loads(self.rfile.read(length) or b'{}')
                with fake.arrived:
                    fake.requests.append((self.path, dict(self.headers), body))
                    answer = (fake.queue.pop(0) if fake.queue else fake.default
                              or (500, {'error': 'nothing queued'}, 'application/json', 0.0))
                    fake.arrived.notify_all()
                status, payload, content_type, delay = answer
                if payload == HANG:
                    fake.released.wait(120)
                    return
                if delay:
                    fake.released.wait(delay)
                data = payload if isinstance(payload, bytes) else json.dumps(payload).encode()
                try:
                    self.send_response(status)
                    self.send_header('Content-Type', content_type)
                    self.send_header('Content-Length', str(len(data)))
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    pass

            def log_message(self, *args: Any) -> None:
                pass

        self.server = ThreadingHTTPServer(('127.0.0.1', 0), Handler)
        self.server.daemon_threads = True
        self.server.block_on_close = False
        self.url = f'http://127.0.0.1:{self.server.server_address[1]}'
        self.thread = threading.Thread(target=self.server.serve_forever, args=(0.05,),
                                       daemon=True)
        self.thread.start()

    def reply(self, payload: Any, status: int = 200, delay: float = 0.0,
              content_type: str = 'application/json') -> None:
        """Queue one answer: a JSON payload, or bytes sent as `content_type`."""
        self.queue.append((status, payload, content_type, delay))

    def hang(self) -> None:
        """Queue one request that never gets an answer (until `close`)."""
        self.queue.append((200, HANG, '', 0.0))

    def wait_for_requests(self, count: int, timeout: float = 30.0) -> bool:
        """Block until `count` requests arrived; return False on timeout."""
        with self.arrived:
            return self.arrived.wait_for(lambda: len(self.requests) >= count, timeout)

    def close(self) -> None:
        """Release hanging requests and stop the server."""
        self.released.set()
        self.server.shutdown()
        self.server.server_close()


def dead_url() -> str:
    """Return a URL on a local port nothing listens on (connection refused)."""
    with socket.socket() as sock:
        sock.bind(('127.0.0.1', 0))
        port = sock.getsockname()[1]
    return f'http://127.0.0.1:{port}'


def chat_reply(content: Optional[str], refusal: Optional[str] = None,
               reason: str = 'stop') -> Dict[str, Any]:
    """Return an OpenAI chat completion body."""
    message: Dict[str, Any] = {'role': 'assistant', 'content': content}
    if refusal:
        message['refusal'] = refusal
    return {'id': 'c1', 'object': 'chat.completion', 'created': 0, 'model': 'm',
            'choices': [{'index': 0, 'message': message, 'finish_reason': reason}]}
