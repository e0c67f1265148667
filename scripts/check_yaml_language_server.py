"""Check the committed schemas in a real yaml-language-server, as an editor would use them.

It opens each file over the Language Server Protocol (stdio), lets the server resolve the file's
``# yaml-language-server: $schema=...`` modeline, and prints the diagnostics it publishes. The
shipped files must get none; a copy with a misspelt field and a negative count must get both.
The server is an npm package, not a project dependency:

    npm install --prefix /tmp/yls yaml-language-server@1
    .venv/bin/python scripts/check_yaml_language_server.py /tmp/yls/node_modules/.bin/yaml-language-server
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent


class Server:
    def __init__(self, exe: str) -> None:
        self.proc = subprocess.Popen(
            [exe, "--stdio"], stdin=subprocess.PIPE, stdout=subprocess.PIPE
        )
        self.next_id = 0

    def send(self, method: str, params: dict[str, Any], request: bool = False) -> None:
        message: dict[str, Any] = {"jsonrpc": "2.0", "method": method, "params": params}
        if request:
            self.next_id += 1
            message["id"] = self.next_id
        body = json.dumps(message).encode()
        assert self.proc.stdin is not None
        self.proc.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.proc.stdin.flush()

    def receive(self) -> dict[str, Any]:
        assert self.proc.stdout is not None
        length = 0
        while line := self.proc.stdout.readline().strip():
            if line.lower().startswith(b"content-length:"):
                length = int(line.split(b":")[1])
        return json.loads(self.proc.stdout.read(length))

    def diagnostics(self, uri: str, timeout: float = 20.0) -> list[dict[str, Any]]:
        deadline = time.time() + timeout
        while time.time() < deadline:
            message = self.receive()
            if message.get("id") is not None and "method" in message:  # a server request: answer it
                self.reply(message)
            elif (
                message.get("method") == "textDocument/publishDiagnostics"
                and message["params"]["uri"] == uri
            ):
                return list(message["params"]["diagnostics"])
        raise TimeoutError(uri)

    def reply(self, message: dict[str, Any]) -> None:
        result: Any = (
            [{"validate": True, "schemaStore": {"enable": False}}]
            if message["method"] == "workspace/configuration"
            else None
        )
        body = json.dumps({"jsonrpc": "2.0", "id": message["id"], "result": result}).encode()
        assert self.proc.stdin is not None
        self.proc.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.proc.stdin.flush()


def main(exe: str) -> int:
    server = Server(exe)
    server.send(
        "initialize",
        {"processId": None, "rootUri": REPO.as_uri(), "capabilities": {}},
        request=True,
    )
    while "result" not in server.receive():
        pass
    server.send("initialized", {})
    server.send(
        "workspace/didChangeConfiguration",
        {"settings": {"yaml": {"validate": True, "schemaStore": {"enable": False}}}},
    )
    shipped = [
        REPO / "codebook/codebook.yaml",
        REPO / "codebook/layout.yaml",
        REPO / "codebook/plan.yaml",
        *sorted((REPO / "codebook/scenarios").glob("*.yaml"))[:2],
    ]
    failures = 0
    with tempfile.TemporaryDirectory(dir=REPO / "codebook/scenarios") as tmp:
        bad = Path(tmp) / "bad.yaml"
        text = shipped[3].read_text().replace("../../schemas/", "../../../schemas/")
        bad.write_text(
            text.replace("    speed:", "    spedd:", 1).replace("count: 3,", "count: -3,", 1)
        )
        for path, expect_errors in [*((p, False) for p in shipped), (bad, True)]:
            uri = path.as_uri()
            server.send(
                "textDocument/didOpen",
                {
                    "textDocument": {
                        "uri": uri,
                        "languageId": "yaml",
                        "version": 1,
                        "text": path.read_text(),
                    }
                },
            )
            found = server.diagnostics(uri)
            messages = [f"line {d['range']['start']['line'] + 1}: {d['message']}" for d in found]
            ok = bool(found) == expect_errors
            failures += not ok
            print(
                f"{'ok ' if ok else 'BAD'} {path.relative_to(REPO)}: {len(found)} diagnostic(s)",
                *messages[:4],
                sep="\n    ",
            )
    server.proc.kill()
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "yaml-language-server"))
