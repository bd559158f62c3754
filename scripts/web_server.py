#!/usr/bin/env python3
"""Static file server for the browser build, cross-origin isolated.

The explorer's engine runs on a Web Worker thread sharing the module's
memory (SharedArrayBuffer), which browsers allow only on a page served with
  Cross-Origin-Opener-Policy: same-origin
  Cross-Origin-Embedder-Policy: require-corp
This is Python's http.server with those two headers on every answer.
  web_server.py PORT DIRECTORY        (binds 127.0.0.1 only)
"""
import functools
import http.server
import sys


class IsolatedHandler(http.server.SimpleHTTPRequestHandler):
    def end_headers(self):
        self.send_header("Cross-Origin-Opener-Policy", "same-origin")
        self.send_header("Cross-Origin-Embedder-Policy", "require-corp")
        self.send_header("Cache-Control", "no-store")  # a rebuilt page is never served stale
        super().end_headers()


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: web_server.py PORT DIRECTORY")
    port, directory = int(sys.argv[1]), sys.argv[2]
    handler = functools.partial(IsolatedHandler, directory=directory)
    IsolatedHandler.extensions_map[".wasm"] = "application/wasm"
    with http.server.ThreadingHTTPServer(("127.0.0.1", port), handler) as server:
        server.serve_forever()


if __name__ == "__main__":
    main()
