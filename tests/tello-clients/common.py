"""Shared by the real-client scripts: what the client sent, checkpoints with the test, JSON output.

The scripts use djitellopy 2.5.0 exactly as published. They only listen to its logger (to count the
datagrams it sent, so a retry after its 7 s answer timeout shows up) and print one JSON object per line:
  {"checkpoint": name, ...}  then wait for a line on stdin (the test reads the simulated positions)
  {"result": {...}}          at the end, or {"error": "...", "result": {...}} when a call raised
"""

import asyncio
import contextlib
import json
import logging
import os
import re
import sys
import time
import traceback

SENT = []  # every command djitellopy sent, in order (its own INFO log lines)
_SEND = re.compile(r"^Send command(?: \(no response expected\))?: '(.*)'$")


class _Recorder(logging.Handler):
    def emit(self, record):
        m = _SEND.match(record.getMessage())
        if m:
            SENT.append(m.group(1))


def listen(logger):
    logger.setLevel(logging.INFO)
    logger.addHandler(_Recorder())
    # djitellopy's own handler prints to stderr; the test keeps stderr for diagnostics.


class Listen:
    """tello-asyncio's own prints (`SEND <command>`, `RECEIVED ok`) on stdout, under
    `contextlib.redirect_stdout(listen)`: `SEND` lines are recorded in `sent`, everything goes to
    stderr, so stdout carries only the JSON lines below."""

    def __init__(self):
        self.sent = []

    def write(self, text):
        for line in text.splitlines():
            if line.startswith("SEND "):
                self.sent.append(line[5:])
        sys.stderr.write(text)

    def flush(self):
        sys.stderr.flush()


def emit(obj):
    sys.stdout.write(json.dumps(obj) + "\n")
    sys.stdout.flush()


def checkpoint(name, **extra):
    emit({"checkpoint": name, **extra})
    line = sys.stdin.readline()
    if not line:
        raise SystemExit("stdin closed at checkpoint " + name)


def timed(fn):
    t0 = time.monotonic()
    value = fn()
    return value, round(time.monotonic() - t0, 3)


def stepper(result):
    """A djitellopy script's `step(name, fn, check=True)`: calls fn, records its value and duration
    in result["steps"], then (check) holds a checkpoint so the test reads the positions."""
    result.setdefault("steps", [])

    def step(name, fn, check=True):
        value, seconds = timed(fn)
        result["steps"].append({"call": name, "value": value, "s": seconds})
        if check:
            checkpoint(name, value=value)
        return value

    return step


def async_stepper(result, listen):
    """The same for tello-asyncio: `await step(name, call, check=True)` awaits call() with the
    library's prints going to `listen` (a Listen)."""
    result.setdefault("steps", [])

    async def step(name, call, check=True):
        loop = asyncio.get_running_loop()
        t0 = loop.time()
        with contextlib.redirect_stdout(listen):
            value = await call()
        result["steps"].append({"call": name, "value": value, "s": round(loop.time() - t0, 3)})
        if check:
            checkpoint(name, value=value)
        return value

    return step


def run(main, result, sent):
    """Runs main(), then prints {"result": result} with result["sent"] = the commands in `sent`; when
    main raises, {"error", "trace", "result"} instead (what happened, not a bare traceback), and the
    process ends at once: not sys.exit, for djitellopy's Tello.__del__ would send `land` at interpreter
    shutdown, when its receiver thread no longer runs, and wait 3 × 7 s for an answer it cannot read."""
    try:
        main()
    except Exception as e:
        result["sent"] = list(sent)
        emit({"error": f"{type(e).__name__}: {e}", "trace": traceback.format_exc(), "result": result})
        os._exit(1)
    result["sent"] = list(sent)
    emit({"result": result})
