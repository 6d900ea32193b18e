#!/usr/bin/env python3
"""One batch job: runs `hexsweep run` for one manifest row and records the result.

Usage (from workflow/Snakefile):
  run_job.py --spec JSON --outdir DIR/NAME --record DIR/NAME/job.json
             --log DIR/NAME/hexsweep.log --threads N --attempt K --attempts M

Input:  --spec, a JSON object {hexsweep, name, input, config, options,
        options_error} (input/config "" when not given).
Output: DIR/NAME/ gets hexsweep's files (report.json, report.html, ...);
        hexsweep.log its stdout and stderr; job.json (written last,
        atomically) the record the summary is built from:
          name, input, config, options, command, exit_code, message (the
          one-line error, null on success), signal, report ("report.json" if
          this run wrote it, else null), stale_report (an older report.json
          is still in the folder), wall_s, attempt, host, slurm_job_id,
          started (UTC, ISO 8601).
Exit:   0 when the run ended with a documented hexsweep exit code (0-8,
        docs/exit-codes.md): the code is the result, not a failure of the job.
        1 when hexsweep was killed or gave an undocumented code (transient:
        a signal, out of memory) and this is not the last attempt, so that
        Snakemake retries it with more memory and time; on the last attempt
        that result is recorded too (code 128 + signal) and the job ends 0.
"""
import argparse
import datetime
import json
import os
import signal
import socket
import subprocess
import sys
import time

DOCUMENTED_CODES = range(0, 9)


def write_atomic(path, text):
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def file_identity(path):
    """(inode, mtime) of path, or None; hexsweep replaces report.json by rename."""
    try:
        st = os.stat(path)
        return (st.st_ino, st.st_mtime_ns)
    except FileNotFoundError:
        return None


def last_line(text):
    """The one-line error: hexsweep's last stderr line ("hexsweep: <file>:
    <problem>"); for a usage error, CLI11's message above its hint line."""
    lines = [l.strip() for l in text.splitlines() if l.strip() and not l.startswith("Run with --help")]
    return lines[-1] if lines else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spec", required=True)
    ap.add_argument("--outdir", required=True)
    ap.add_argument("--record", required=True)
    ap.add_argument("--log", required=True)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--attempt", type=int, default=1)
    ap.add_argument("--attempts", type=int, default=1)
    a = ap.parse_args()
    spec = json.loads(a.spec)

    os.makedirs(a.outdir, exist_ok=True)
    report = os.path.join(a.outdir, "report.json")
    before = file_identity(report)
    started = datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat()
    t0 = time.monotonic()

    cmd = [spec["hexsweep"], "run"]
    if spec["input"]:
        cmd.append(spec["input"])
    if spec["config"]:
        cmd += ["-c", spec["config"]]
    cmd += ["-o", a.outdir, "--threads", str(a.threads)] + spec["options"]

    sig = None
    if spec.get("options_error"):
        # The row's options cannot be split into arguments: a usage error of
        # this row, reported like hexsweep reports its own (exit 1).
        code = 1
        out, err = "", f"workflow: {spec['options_error']}\n"
        message = last_line(err)
    else:
        try:
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, errors="replace")
            code, out, err = p.returncode, p.stdout, p.stderr
        except OSError as e:
            code, out, err = 127, "", f"workflow: {spec['hexsweep']}: cannot run ({e.strerror})\n"
        if code < 0:
            sig = -code
            code = 128 + sig
            try:
                signame = signal.Signals(sig).name
            except ValueError:
                signame = f"signal {sig}"
            err += f"workflow: hexsweep was killed by {signame} (out of memory or cancelled)\n"
        message = last_line(err) if code != 0 else None
    wall = time.monotonic() - t0

    log = (f"$ {' '.join(cmd)}\n# attempt {a.attempt} of {a.attempts}, exit {code}\n"
           f"--- stdout\n{out}--- stderr\n{err}")
    write_atomic(a.log, log)

    after = file_identity(report)
    fresh = after is not None and after != before
    summary = f"{spec['name']}: exit {code}" + (f" ({message})" if message else "")
    if code not in DOCUMENTED_CODES and a.attempt < a.attempts:
        print(f"{summary}; attempt {a.attempt} of {a.attempts}, will be retried", file=sys.stderr)
        return 1

    record = {
        "name": spec["name"],
        "input": spec["input"],
        "config": spec["config"],
        "options": spec["options"],
        "command": cmd,
        "exit_code": code,
        "message": message,
        "signal": sig,
        "report": "report.json" if fresh else None,
        "stale_report": after is not None and not fresh,
        "wall_s": round(wall, 3),
        "attempt": a.attempt,
        "host": socket.gethostname(),
        "slurm_job_id": os.environ.get("SLURM_JOB_ID"),
        "started": started,
    }
    write_atomic(a.record, json.dumps(record, indent=2) + "\n")
    print(summary)
    return 0


if __name__ == "__main__":
    sys.exit(main())
