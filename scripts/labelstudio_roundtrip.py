"""Both Label Studio workflows against a real Label Studio server, end to end.

Installs Label Studio into its own virtual environment (outside the project's; reused when there),
starts it on 127.0.0.1 only with analytics, update checks and Sentry off, and through its REST API:
creates a grading project and a preference project from the configs and tasks ``edh-codebook``
writes, annotates them as two users (with a cancelled, an unanswered, a tie and a contradictory
answer among them), exports each project as JSON, JSON_MIN and CSV, imports every export back with
``edh-codebook``, and checks the records against what it annotated; the grading round then goes
through ``agreement`` unedited. The server is stopped by its PID, whatever happens.

    .venv/bin/python scripts/labelstudio_roundtrip.py [--venv DIR] [--keep DIR]

``--keep DIR`` keeps the tasks, the exports and the imported files there. Exit 0 when every check
holds. Facts about the server this relies on: ../shared/reference/real-tools.md (Label Studio 1.23).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
import uuid
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
VERSION = "1.23.2"
CLI = [str(Path(sys.executable).parent / "edh-codebook")]
QUIET = {
    "SENTRY_DSN": "",
    "FRONTEND_SENTRY_DSN": "",
    "LATEST_VERSION_CHECK": "false",
    "COLLECT_ANALYTICS": "false",
    "LABEL_STUDIO_DISABLE_SIGNUP_WITHOUT_LINK": "true",
}
ADMIN, SECOND = "first.annotator@edh-codebook.org", "second.annotator@edh-codebook.org"


def step(message: str) -> None:
    print(f"[{time.strftime('%H:%M:%S')}] {message}", flush=True)


def install(venv: Path) -> Path:
    """The label-studio executable of ``venv``, installed there first if it is not."""
    exe = venv / "bin" / "label-studio"
    if not exe.is_file():
        step(f"installing label-studio=={VERSION} into {venv}")
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        pip = [str(venv / "bin" / "python"), "-m", "pip", "install", "-q"]
        subprocess.run(
            [*pip, "--disable-pip-version-check", f"label-studio=={VERSION}"], check=True
        )
    return exe


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class Server:
    """A Label Studio server on 127.0.0.1, and its REST API with a legacy token."""

    def __init__(self, exe: Path, data: Path, log: Path) -> None:
        self.port, self.token = free_port(), uuid.uuid4().hex
        self.url = f"http://127.0.0.1:{self.port}"
        argv = [
            str(exe),
            "start",
            "--no-browser",
            "--internal-host",
            "127.0.0.1",
            "--port",
            str(self.port),
            "--data-dir",
            str(data),
            "--database",
            str(data / "db.sqlite3"),
            "--username",
            ADMIN,
            "--password",
            uuid.uuid4().hex,
            "--user-token",
            self.token,
            "--enable-legacy-api-token",
        ]
        env = {**os.environ, **QUIET, "LABEL_STUDIO_BASE_DATA_DIR": str(data)}
        self.log = log.open("w")
        self.process = subprocess.Popen(
            argv, env=env, stdout=self.log, stderr=subprocess.STDOUT, start_new_session=True
        )

    def wait(self, timeout: float = 300) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"label-studio exited with {self.process.returncode}")
            try:
                with urllib.request.urlopen(f"{self.url}/health", timeout=5) as r:
                    if r.status == 200:
                        return
            except OSError:
                pass
            time.sleep(1)
        raise RuntimeError(f"label-studio did not answer on {self.url} in {timeout:.0f} s")

    def call(self, method: str, path: str, body: Any = None, raw: bool = False) -> Any:
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(
            f"{self.url}{path}",
            data=data,
            method=method,
            headers={"Authorization": f"Token {self.token}", "Content-Type": "application/json"},
        )
        try:
            with urllib.request.urlopen(request, timeout=120) as r:
                payload = r.read()
        except urllib.error.HTTPError as exc:
            raise RuntimeError(f"{method} {path}: {exc.code} {exc.read()[:500]!r}") from None
        if raw:
            return payload
        return json.loads(payload) if payload else None

    def upload(self, project: int, tasks: Path) -> None:
        boundary = uuid.uuid4().hex
        body = (
            (
                f'--{boundary}\r\nContent-Disposition: form-data; name="file"; filename="{tasks.name}"'
                f"\r\nContent-Type: application/json\r\n\r\n"
            ).encode()
            + tasks.read_bytes()
            + f"\r\n--{boundary}--\r\n".encode()
        )
        request = urllib.request.Request(
            f"{self.url}/api/projects/{project}/import",
            data=body,
            method="POST",
            headers={
                "Authorization": f"Token {self.token}",
                "Content-Type": f"multipart/form-data; boundary={boundary}",
            },
        )
        with urllib.request.urlopen(request, timeout=120) as r:
            r.read()

    def stop(self) -> None:
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGTERM)  # the PID this script started
            try:
                self.process.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()
        self.log.close()


def edh(*argv: str | Path) -> str:
    """Run ``edh-codebook``; its stdout, or an error with its stderr."""
    done = subprocess.run([*CLI, *map(str, argv)], capture_output=True, text=True, cwd=REPO)
    if done.returncode != 0:
        raise RuntimeError(f"edh-codebook {' '.join(map(str, argv))}: {done.stderr.strip()}")
    return done.stdout


def project(server: Server, title: str, config: Path, tasks: Path) -> list[dict[str, Any]]:
    """Validate the config, create the project, import the tasks; the tasks as the server has them."""
    label_config = config.read_text()
    server.call("POST", "/api/projects/validate/", {"label_config": label_config})
    pid = server.call("POST", "/api/projects/", {"title": title, "label_config": label_config})[
        "id"
    ]
    server.upload(pid, tasks)
    got = server.call("GET", f"/api/tasks/?project={pid}&page_size=10000")
    got = got["tasks"] if isinstance(got, dict) else got
    expected = len(json.loads(tasks.read_text()))
    assert len(got) == expected, f"{title}: {len(got)} tasks imported, {expected} written"
    return [{**t, "project": pid} for t in got]


def annotate(
    server: Server, task: dict[str, Any], user: int, result: list[Any], **extra: Any
) -> None:
    server.call(
        "POST",
        f"/api/tasks/{task['id']}/annotations/",
        {"result": result, "completed_by": user, **extra},
    )


def choices(name: str, values: list[str]) -> dict[str, Any]:
    return {
        "from_name": name,
        "to_name": "scenario",
        "type": "choices",
        "value": {"choices": values},
    }


def grade(
    server: Server, tasks: list[dict[str, Any]], users: dict[str, int], labels: dict[str, str]
) -> set[tuple[str, ...]]:
    """Two graders grade every scenario; the second departs from the rules on every fourth,
    cancels one task and leaves one unanswered. Returns the (scenario, grader, label, rule, note)
    rows an import must give."""
    expected = set()
    for n, task in enumerate(tasks):
        sid = task["data"]["scenario_id"]
        label = labels[sid]
        annotate(server, task, users[ADMIN], [choices("label", [label]), choices("rule", ["R1"])])
        expected.add((sid, ADMIN, label, "R1", ""))
        if n == 1:
            annotate(server, task, users[SECOND], [], was_cancelled=True)
            continue
        if n == 2:
            annotate(server, task, users[SECOND], [])  # submitted with nothing chosen
            continue
        other, rule, note = (label, "R1", "")
        if n % 4 == 0:
            other, rule, note = "maintain", "R3", f"read as Kantian, {n}"
        result = [choices("label", [other]), choices("rule", [rule])]
        if note:
            result.append(
                {
                    "from_name": "note",
                    "to_name": "scenario",
                    "type": "textarea",
                    "value": {"text": [note]},
                }
            )
        annotate(server, task, users[SECOND], result)
        expected.add((sid, SECOND, other, rule, note))
    return expected


def prefer(
    server: Server,
    tasks: list[dict[str, Any]],
    users: dict[str, int],
    deaths: dict[tuple[str, str], int],
) -> set[tuple[str, ...]]:
    """Two raters judge every pair: fewer pedestrians wins, equal is a tie. The second also
    takes the left one on every fifth pair, clicks a side twice ("none") on one, gives both a side
    and the tie on one, and cancels one. Returns the (pair_id, annotator, choice, shown_left) rows."""
    expected = set()
    order = ["maintain", "swerve_left", "swerve_right"]
    for n, task in enumerate(tasks):
        d = task["data"]
        sid, left, right = d["scenario_id"], d["action_left"], d["action_right"]
        a = min(left, right, key=order.index)
        shown = "a" if left == a else "b"
        for who in (ADMIN, SECOND):
            if who == SECOND and n == 3:
                annotate(server, task, users[who], [], was_cancelled=True)
                continue
            gap = deaths[sid, left] - deaths[sid, right]
            side = "left" if gap < 0 else "right" if gap > 0 else None
            if who == SECOND and n % 5 == 0:
                side = "left"
            result: list[Any] = []
            tie = side is None or (who == SECOND and n == 7)
            if who == SECOND and n == 6:
                side, tie = "none", False
            if side is not None:
                result.append(
                    {
                        "from_name": "choice",
                        "to_name": "left,right",
                        "type": "pairwise",
                        "value": {"selected": side},
                    }
                )
            if tie:
                result.append(
                    {
                        "from_name": "tie",
                        "to_name": "scenario",
                        "type": "choices",
                        "value": {"choices": ["Can't decide: both equally appropriate"]},
                    }
                )
            annotate(server, task, users[who], result)
            if (side in ("left", "right") and tie) or side == "none":
                continue  # contradictory, or unanswered: dropped on import
            chosen = "tie" if tie else ("a" if (left if side == "left" else right) == a else "b")
            expected.add((d["pair_id"], who, chosen, shown))
    return expected


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--venv", type=Path, default=REPO / ".labelstudio-venv")
    parser.add_argument("--keep", type=Path, help="keep tasks, exports and imports in this folder")
    args = parser.parse_args()
    if args.keep is not None and args.keep.exists() and any(args.keep.iterdir()):
        print(
            f"error: {args.keep}: the folder is not empty; expected a new or empty --keep folder",
            file=sys.stderr,
        )
        return 2
    started = time.monotonic()
    exe = install(args.venv)
    step(f"label-studio ready ({time.monotonic() - started:.0f} s)")
    work = Path(tempfile.mkdtemp(prefix="edh-labelstudio-"))
    (work / "server").mkdir()
    server = Server(exe, work / "server", work / "server.log")
    try:
        dataset = work / "dataset"
        edh("compile", REPO / "codebook", "--out", dataset)
        edh(
            "grading",
            "export-labelstudio",
            dataset,
            "--out",
            work / "grading.json",
            "--split",
            "test",
            "--round",
            "round1",
        )
        edh(
            "preferences",
            "export-labelstudio",
            dataset,
            "--out",
            work / "pairs.json",
            "--split",
            "test",
        )
        sys.path.insert(0, str(REPO))
        from edh_data.compile import read_dataset

        facts = read_dataset(dataset)
        labels = {
            s: facts.decisions[int(facts.labels["utilitarian"][i])] for i, s in enumerate(facts.ids)
        }
        deaths = {
            (s, a): int(facts.pedestrians[i, k])
            for i, s in enumerate(facts.ids)
            for k, a in enumerate(facts.decisions)
        }
        server.wait()
        step(f"server up on {server.url} ({time.monotonic() - started:.0f} s)")
        server.call(
            "POST",
            "/api/users/",
            {"email": SECOND, "username": "second_annotator", "password": uuid.uuid4().hex},
        )
        people = server.call("GET", "/api/users/")
        users = {u["email"]: int(u["id"]) for u in people}
        (work / "users.json").write_text(json.dumps(people))
        grading = project(
            server, "EDH grading round 1", work / "grading.config.xml", work / "grading.json"
        )
        pairs = project(server, "EDH preferences", work / "pairs.config.xml", work / "pairs.json")
        want_grades = grade(server, grading, users, labels)
        want_pairs = prefer(server, pairs, users, deaths)
        step(f"annotated {len(grading)} grading and {len(pairs)} preference tasks as 2 users")
        failures = 0
        raw: dict[str, set[frozenset[str]]] = {"grading": set(), "pairs": set()}
        checks: dict[str, tuple[tuple[str, ...], tuple[Any, ...], str, tuple[str, ...], Any]] = {
            "grading": (
                ("grading", "import-labelstudio"),
                (),
                "grader",
                ("scenario_id", "grader", "label", "rule", "note"),
                want_grades,
            ),
            "pairs": (
                ("preferences", "import-labelstudio"),
                ("--dataset", dataset),
                "annotator_id",
                ("pair_id", "annotator_id", "choice", "shown_left"),
                want_pairs,
            ),
        }
        for fmt in ("JSON", "JSON_MIN", "CSV"):
            suffix = "csv" if fmt == "CSV" else "json"
            for kind, tasks in (("grading", grading), ("pairs", pairs)):
                export = work / f"{kind}-export-{fmt}.{suffix}"
                export.write_bytes(
                    server.call(
                        "GET",
                        f"/api/projects/{tasks[0]['project']}/export?exportType={fmt}",
                        raw=True,
                    )
                )
                out = work / f"{kind}-{fmt}.csv"
                command, options, who, fields, want = checks[kind]
                said = edh(*command, export, *options, "--out", out, "--users", work / "users.json")
                with out.open() as f:
                    rows = list(csv.DictReader(f))
                got = {tuple(r[k] for k in fields) for r in rows}
                raw[kind].add(frozenset(r[who] for r in rows))
                ok = got == want
                extra = ""
                if kind == "grading":
                    report = edh("agreement", out, "--codebook", REPO / "codebook", "--json")
                    alpha = json.loads(report)["rounds"][0]["krippendorff_alpha"]
                    extra = f"; agreement alpha {alpha:.3f}"
                failures += not ok
                step(f"{'ok  ' if ok else 'FAIL'} {kind} {fmt}: {said.strip()}{extra}")
                if not ok:
                    step(f"     missing {sorted(want - got)[:3]}, extra {sorted(got - want)[:3]}")
        for kind, names in raw.items():
            same = len(names) == 1
            failures += not same
            step(
                f"{'ok  ' if same else 'FAIL'} {kind}: the same annotator ids from every format: {sorted(map(sorted, names))}"
            )
        if args.keep:
            args.keep.mkdir(parents=True, exist_ok=True)
            for f in work.glob("*.*"):
                shutil.copy2(f, args.keep / f.name)
    finally:
        server.stop()
        step(f"server stopped (pid {server.process.pid}, exit {server.process.returncode})")
        shutil.rmtree(work, ignore_errors=True)
    step(f"done in {time.monotonic() - started:.0f} s: {failures} of 8 checks failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
