"""The HTTP side of `bakebot-web`: routes, validation, static files, Server-Sent Events (stdlib only, no rclpy).

`WebApp` maps requests to a *backend* (the ROS client in `graph.py`, or a fake in tests) with these methods:
`graph_status() -> dict`, `analyze(text) -> dict`, `resolve(verb, obj, context) -> dict`, `start_run(text) -> dict`,
`cancel() -> dict`, `answer_help(answer, request_id, note) -> dict`, `run_snapshot() -> dict`,
`robot_frame() -> dict | None`, `camera_png() -> bytes | None`. Every value from the page is validated here
(`validation.py`) before the backend sees it.
"""
from __future__ import annotations

import base64
import hashlib
import json
import logging
import mimetypes
import os
import re
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote, urlsplit

from bakebot_web import coverage, validation
from bakebot_web.validation import InputError, Limits

STATIC_DIR = Path(__file__).resolve().parent / 'static'
# three.js and urdf-loader, installed from the npm registry by scripts/setup.sh (npm ci in web_vendor/)
VENDOR_DIR = Path(os.environ.get('BAKEBOT_WEB_VENDOR') or
                  Path(__file__).resolve().parents[1] / 'web_vendor' / 'node_modules')
VENDOR_SERVED = ('three/build/', 'three/examples/jsm/', 'urdf-loader/src/')
PAGES = {'/': 'index.html', '/index.html': 'index.html', '/coverage': 'coverage.html',
         '/coverage.html': 'coverage.html'}


def _inline_script_hashes() -> str:
    """CSP sources of the page's inline import map (the only inline script: bare module names)."""
    page = STATIC_DIR / 'index.html'
    html = page.read_text(encoding='utf-8') if page.is_file() else ''
    return ' '.join("'sha256-" + base64.b64encode(hashlib.sha256(m.group(1).encode()).digest()).decode() + "'"
                    for m in re.finditer(r'<script type="importmap">(.*?)</script>', html, re.S))


CSP = ("default-src 'self'; img-src 'self' data: blob:; style-src 'self'; "
       f"script-src 'self' {_inline_script_hashes()}; "
       "connect-src 'self'; frame-ancestors 'none'; base-uri 'none'; form-action 'none'")


@dataclass
class WebConfig:
    """Settings of the web server (from config/bakebot_web.yaml and the command line)."""

    host: str = '127.0.0.1'
    port: int = 8765
    coverage_dir: str = ''
    recipes_dir: str = ''
    sse_period_s: float = 0.2
    robot_period_s: float = 0.2
    graph_period_s: float = 2.0
    sse_keepalive_s: float = 10.0
    limits: Limits = field(default_factory=Limits)


def list_recipes(directory: str | Path | None) -> list[dict]:
    """The bundled example recipes: name (file stem), title (first line) and text."""
    if not directory:
        return []
    path = Path(directory)
    if not path.is_dir():
        return []
    out = []
    for f in sorted(path.glob('*.txt')):
        try:
            text = f.read_text(encoding='utf-8')
        except (OSError, UnicodeDecodeError):
            continue
        first = next((ln.strip() for ln in text.splitlines() if ln.strip()), f.stem)
        out.append({'name': f.stem, 'title': first[:80], 'text': text})
    return out


class WebApp:
    """Routes and live state shared by the handler threads."""

    def __init__(self, backend, config: WebConfig, logger: logging.Logger | None = None) -> None:
        self.backend = backend
        self.config = config
        self.log = logger or logging.getLogger('bakebot_web')
        self.stopping = threading.Event()
        self._static = {p.name: p for p in STATIC_DIR.iterdir() if p.is_file()} if STATIC_DIR.is_dir() else {}

    # -- request handling ---------------------------------------------------------------------
    def allowed_hosts(self, server_port: int) -> set[str]:
        """Host header values accepted (guards against DNS rebinding of the localhost port)."""
        names = {'127.0.0.1', 'localhost', '[::1]', self.config.host}
        if self.config.host in ('0.0.0.0', '::', ''):
            return set()  # bound on every interface: the operator chose to allow any host name
        return {f'{n}:{server_port}' for n in names} | names

    def handle(self, method: str, path: str, headers, body: bytes, server_port: int):
        """Dispatch one request: returns (status, content_type, payload bytes, extra headers) or 'sse'."""
        hosts = self.allowed_hosts(server_port)
        if hosts and headers.get('Host', '') not in hosts:
            return self.json_error(InputError('unexpected Host header', 403))
        url = urlsplit(path)
        route = url.path
        try:
            if method == 'GET':
                return self.get(route)
            if method == 'POST':
                origin = headers.get('Origin')
                if origin and hosts and urlsplit(origin).netloc not in hosts:
                    raise InputError('cross-origin request refused', 403)
                ctype = (headers.get('Content-Type') or '').split(';')[0].strip().lower()
                if ctype != 'application/json':
                    raise InputError('Content-Type must be application/json', 415)
                data = validation.decode_json_body(body, self.config.limits)
                return self.post(route, data)
            raise InputError(f'method {method} not allowed', 405)
        except InputError as exc:
            return self.json_error(exc)
        except Exception as exc:  # noqa: BLE001 - a bug or a graph failure must not kill the server
            self.log.exception('request %s %s failed', method, route)
            return self.json(500, {'ok': False, 'error': f'internal error: {type(exc).__name__}: {exc}'})

    def get(self, route: str):
        """GET routes."""
        if route in PAGES:
            return self.static(PAGES[route])
        if route.startswith('/static/'):
            return self.static(unquote(route[len('/static/'):]))
        if route == '/api/events':
            return 'sse'
        if route == '/api/recipes':
            return self.json(200, {'recipes': list_recipes(self.config.recipes_dir)})
        if route == '/api/graph':
            return self.json(200, self.backend.graph_status())
        if route == '/api/run':
            return self.json(200, self.backend.run_snapshot())
        if route == '/api/robot':
            return self.json(200, {'frame': self.backend.robot_frame()})
        if route == '/api/robot.urdf':
            urdf = getattr(self.backend, 'robot_urdf', lambda: None)()
            if urdf is None:
                return self.json(404, {'error': 'no /robot_description yet'})
            return 200, 'application/xml; charset=utf-8', urdf.encode(), {}
        if route.startswith('/api/mesh/'):
            mesh = getattr(self.backend, 'robot_mesh', lambda _n: None)(route[len('/api/mesh/'):])
            if mesh is None:
                return self.json(404, {'error': 'no such mesh in /robot_description'})
            return 200, mesh[0], mesh[1], {}
        if route.startswith('/vendor/'):
            return self.vendor(unquote(route[len('/vendor/'):]))
        if route == '/api/camera.png':
            png = self.backend.camera_png()
            if png is None:
                raise InputError('no camera image received', 404)
            return 200, 'image/png', png, {}
        if route == '/api/coverage':
            return self.json(200, coverage.load(self.config.coverage_dir))
        if route.startswith('/coverage/plots/'):
            plot = coverage.plot_path(self.config.coverage_dir, unquote(route[len('/coverage/plots/'):]))
            if plot is None:
                raise InputError('no such plot', 404)
            ctype = 'image/svg+xml' if plot.suffix == '.svg' else 'image/png'
            return 200, ctype, plot.read_bytes(), {}
        raise InputError('not found', 404)

    def post(self, route: str, data: dict):
        """POST routes (JSON bodies, validated)."""
        lim = self.config.limits
        if route == '/api/analyze':
            return self.json(200, self.backend.analyze(validation.recipe_text(data, lim)))
        if route == '/api/resolve':
            verb, obj, context = validation.verb_query(data, lim)
            return self.json(200, self.backend.resolve(verb, obj, context))
        if route == '/api/run':
            if 'recipe' in data and not data.get('text'):
                names = [r['name'] for r in list_recipes(self.config.recipes_dir)]
                name = validation.recipe_name(data['recipe'], names)
                data = {'text': next(r['text'] for r in list_recipes(self.config.recipes_dir)
                                     if r['name'] == name)}
            res = self.backend.start_run(validation.recipe_text(data, lim))
            return self.json(200 if res.get('ok') else 409, res)
        if route == '/api/cancel':
            return self.json(200, self.backend.cancel())
        if route == '/api/help':
            answer, request_id, note = validation.help_answer(data, lim)
            res = self.backend.answer_help(answer, request_id, note)
            return self.json(200 if res.get('accepted') else 409, res)
        raise InputError('not found', 404)

    # -- responses ----------------------------------------------------------------------------
    def static(self, name: str):
        """A file shipped in static/ (only names listed at start-up)."""
        path = self._static.get(name)
        if path is None:
            raise InputError('not found', 404)
        ctype = mimetypes.guess_type(path.name)[0] or 'application/octet-stream'
        if ctype.startswith('text/') or ctype in ('application/javascript', 'text/javascript'):
            ctype += '; charset=utf-8'
        return 200, ctype, path.read_bytes(), {}

    def vendor(self, rel: str):
        """A file of the npm-installed browser libraries (three.js, urdf-loader), only under
        ``VENDOR_SERVED`` and never outside ``VENDOR_DIR``."""
        root = VENDOR_DIR.resolve()
        path = (root / rel).resolve()
        inside = root in path.parents and path.relative_to(root).as_posix().startswith(VENDOR_SERVED)
        if not inside or not path.is_file():
            return self.json(404, {'error': 'not found'})
        ctype = 'text/javascript' if path.suffix in ('.js', '.mjs') else (
            mimetypes.guess_type(path.name)[0] or 'application/octet-stream')
        return 200, ctype, path.read_bytes(), {}

    @staticmethod
    def json(status: int, payload) -> tuple:
        """A JSON response."""
        return status, 'application/json; charset=utf-8', json.dumps(payload, allow_nan=False).encode(), {}

    def json_error(self, exc: InputError) -> tuple:
        """The JSON error the page shows."""
        return self.json(exc.status, {'ok': False, 'error': str(exc)})

    # -- server-sent events -------------------------------------------------------------------
    def events(self, write) -> None:
        """Stream 'run', 'robot' and 'graph' events until the client goes away or the server stops.

        The backend hears of each viewer (optional `viewer_joined()` / `viewer_left()`), e.g. to subscribe to the
        camera only while someone watches.
        """
        joined = getattr(self.backend, 'viewer_joined', None)
        left = getattr(self.backend, 'viewer_left', None)
        if joined is not None:
            joined()
        try:
            self._stream(write)
        finally:
            if left is not None:
                left()

    def _stream(self, write) -> None:
        cfg = self.config
        last_run = last_graph = None
        next_robot = next_graph = 0.0
        last_write = time.monotonic()
        while not self.stopping.is_set():
            now = time.monotonic()
            run = json.dumps(self.backend.run_snapshot(), allow_nan=False)
            if run != last_run:
                write('run', run)
                last_run, last_write = run, now
            if now >= next_robot:
                frame = self.backend.robot_frame()
                if frame is not None:
                    write('robot', json.dumps(frame, allow_nan=False))
                    last_write = now
                next_robot = now + cfg.robot_period_s
            if now >= next_graph:
                graph = json.dumps(self.backend.graph_status(), allow_nan=False)
                if graph != last_graph:
                    write('graph', graph)
                    last_graph, last_write = graph, now
                next_graph = now + cfg.graph_period_s
            if now - last_write > cfg.sse_keepalive_s:
                write(None, 'keepalive')
                last_write = now
            self.stopping.wait(cfg.sse_period_s)


def make_handler(app: WebApp):
    """A BaseHTTPRequestHandler class bound to `app`."""

    class Handler(BaseHTTPRequestHandler):
        """One request: hands it to the app and writes the response (or the event stream)."""

        server_version = 'bakebot-web/0.1'
        protocol_version = 'HTTP/1.1'

        def log_message(self, fmt, *args) -> None:
            """The access log goes to the app's logger (debug), not to stderr."""
            app.log.debug('%s %s', self.address_string(), fmt % args)

        def _send(self, result) -> None:
            status, ctype, payload, extra = result
            self.send_response(status)
            self.send_header('Content-Type', ctype)
            self.send_header('Content-Length', str(len(payload)))
            self.send_header('X-Content-Type-Options', 'nosniff')
            self.send_header('Referrer-Policy', 'no-referrer')
            self.send_header('Content-Security-Policy', CSP)
            self.send_header('Cache-Control', 'no-store')
            for k, v in extra.items():
                self.send_header(k, v)
            self.end_headers()
            if self.command != 'HEAD':
                self.wfile.write(payload)

        def _body(self) -> bytes | None:
            length = self.headers.get('Content-Length')
            try:
                n = int(length) if length is not None else 0
            except ValueError:
                n = -1
            if n < 0:
                self._send(app.json_error(InputError('bad Content-Length')))
                return None
            if n > app.config.limits.max_body_bytes:
                self.close_connection = True
                self._send(app.json_error(InputError(
                    f'request body too large ({n} bytes, at most {app.config.limits.max_body_bytes})', 413)))
                return None
            return self.rfile.read(n) if n else b''

        def do_GET(self) -> None:  # noqa: N802 - http.server API
            """GET: pages, static files, JSON, the event stream."""
            result = app.handle('GET', self.path, self.headers, b'', self.server.server_address[1])
            if result == 'sse':
                self._sse()
            else:
                self._send(result)

        def do_POST(self) -> None:  # noqa: N802 - http.server API
            """POST: JSON requests (validated)."""
            body = self._body()
            if body is None:
                return
            self._send(app.handle('POST', self.path, self.headers, body, self.server.server_address[1]))

        def do_PUT(self) -> None:  # noqa: N802
            """Other methods: 405."""
            self._send(app.json_error(InputError('method PUT not allowed', 405)))

        do_DELETE = do_PATCH = do_PUT  # noqa: N815

        def _sse(self) -> None:
            self.close_connection = True
            self.send_response(200)
            self.send_header('Content-Type', 'text/event-stream; charset=utf-8')
            self.send_header('Cache-Control', 'no-store')
            self.send_header('X-Content-Type-Options', 'nosniff')
            self.send_header('Connection', 'close')
            self.end_headers()

            def write(event: str | None, data: str) -> None:
                if event is None:
                    chunk = f': {data}\n\n'
                else:
                    chunk = f'event: {event}\ndata: {data}\n\n'
                self.wfile.write(chunk.encode('utf-8'))
                self.wfile.flush()

            try:
                write(None, 'hello')
                app.events(write)
            except (BrokenPipeError, ConnectionResetError, ConnectionAbortedError, TimeoutError):
                pass

    return Handler


class WebServer:
    """ThreadingHTTPServer running `WebApp` in a background thread."""

    def __init__(self, app: WebApp) -> None:
        self.app = app
        ThreadingHTTPServer.daemon_threads = True
        self.httpd = ThreadingHTTPServer((app.config.host, app.config.port), make_handler(app))
        self.httpd.daemon_threads = True
        self._thread: threading.Thread | None = None

    @property
    def url(self) -> str:
        """Base URL of the server."""
        host, port = self.httpd.server_address[:2]
        return f'http://{host}:{port}'

    @property
    def port(self) -> int:
        """The port bound (useful with port 0)."""
        return self.httpd.server_address[1]

    def start(self) -> None:
        """Serve in a background thread."""
        self._thread = threading.Thread(target=self.httpd.serve_forever, kwargs={'poll_interval': 0.2},
                                        daemon=True, name='bakebot-web-http')
        self._thread.start()

    def stop(self) -> None:
        """Stop serving and close the socket (SSE streams end within one period)."""
        self.app.stopping.set()
        self.httpd.shutdown()
        self.httpd.server_close()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
