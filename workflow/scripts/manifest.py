"""Reads a batch manifest: the CSV that lists the models of a batch run.

Input:  a CSV file with a header row naming (at least) the columns
        name,input,config,options (docs/batch.md). Blank lines and lines whose
        first cell starts with '#' are skipped; other columns are ignored.
Output: a list of Row (in file order) or ManifestError with one line
        "<file>:<line>: <problem>".

Only what would stop the whole batch is an error here: a file that cannot be
read, a missing column, a name that cannot be a folder or is used twice. A
row whose model or config is missing or wrong is a valid row: its
`hexsweep run` job fails with that problem's exit code (docs/exit-codes.md)
and the other rows still run.

Paths in `input` and `config` are relative to the manifest's folder (so a
catalogue can be moved with its manifest); they are returned absolute.
`options` is split like a shell command line (shlex); an unbalanced quote is
kept as `options_error`, which the job reports as a usage error (exit 1).
"""
import csv
import os
import re
import shlex
import sys
from dataclasses import dataclass, field
from typing import List, Optional

COLUMNS = ("name", "input", "config", "options")
NAME_PATTERN = r"[A-Za-z0-9][A-Za-z0-9._-]*"
# Names that would collide with the summary files in the output folder.
RESERVED_NAMES = ("summary.csv", "summary.md", "summary.html")


class ManifestError(Exception):
    pass


@dataclass
class Row:
    name: str
    input: str  # absolute path, or "" for hexsweep's built-in example
    config: str  # absolute path, or "" for none (automatic constraints)
    options: List[str] = field(default_factory=list)
    options_error: Optional[str] = None  # why `options` could not be split
    line: int = 0  # line number in the manifest (1-based)


def _resolve(base: str, path: str) -> str:
    if not path:
        return ""
    path = os.path.expanduser(path)
    return os.path.normpath(path if os.path.isabs(path) else os.path.join(base, path))


def read_manifest(path: str) -> List[Row]:
    try:
        with open(path, newline="", encoding="utf-8") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        reason = e.strerror if isinstance(e, OSError) and e.strerror else str(e)
        raise ManifestError(f"{path}: cannot read the manifest ({reason})")
    base = os.path.dirname(os.path.abspath(path))
    reader = csv.reader(text.splitlines())
    header = None
    rows: List[Row] = []
    seen = {}
    try:
        for record in reader:
            line = reader.line_num
            if not record or all(not c.strip() for c in record) or record[0].lstrip().startswith("#"):
                continue
            cells = [c.strip() for c in record]
            if header is None:
                header = cells
                missing = [c for c in COLUMNS if c not in header]
                if missing:
                    raise ManifestError(
                        f"{path}:{line}: the header lacks the column(s) {', '.join(missing)} "
                        f"(expected {','.join(COLUMNS)})")
                dup = sorted({c for c in header if header.count(c) > 1 and c in COLUMNS})
                if dup:
                    raise ManifestError(f"{path}:{line}: the header names {', '.join(dup)} twice")
                continue
            if len(cells) > len(header):
                raise ManifestError(
                    f"{path}:{line}: {len(cells)} fields but the header has {len(header)} "
                    "(quote fields that contain commas)")
            cells += [""] * (len(header) - len(cells))
            value = dict(zip(header, cells))
            name = value["name"]
            if not re.fullmatch(NAME_PATTERN, name) or name in RESERVED_NAMES:
                raise ManifestError(
                    f"{path}:{line}: name '{name}' cannot be an output folder name "
                    "(letters, digits, '.', '_', '-', not starting with '.', '_' or '-'; "
                    f"not {', '.join(RESERVED_NAMES)})")
            if name in seen:
                raise ManifestError(f"{path}:{line}: name '{name}' is already used on line {seen[name]}")
            seen[name] = line
            options, options_error = [], None
            try:
                options = shlex.split(value["options"])
            except ValueError as e:
                options_error = f"{path}:{line}: options '{value['options']}': {e}"
            rows.append(Row(name=name, input=_resolve(base, value["input"]), config=_resolve(base, value["config"]),
                            options=options, options_error=options_error, line=line))
    except csv.Error as e:
        raise ManifestError(f"{path}:{reader.line_num}: not valid CSV ({e})")
    if header is None:
        raise ManifestError(f"{path}: empty manifest (no header row {','.join(COLUMNS)})")
    if not rows:
        raise ManifestError(f"{path}: the manifest lists no models (only a header)")
    return rows


def main(argv):
    """`python3 workflow/scripts/manifest.py MODELS.csv`: checks a manifest
    before a batch run; prints one line per model (name, then the paths and
    options as the jobs will use them), or the error; exit 0 or 1."""
    if len(argv) != 2:
        print("usage: manifest.py MODELS.csv", file=sys.stderr)
        return 1
    try:
        rows = read_manifest(argv[1])
    except ManifestError as e:
        print(f"manifest: {e}", file=sys.stderr)
        return 1
    for r in rows:
        extra = f"  (options: {r.options_error})" if r.options_error else ""
        print(f"{r.name}\tinput={r.input or '(built-in U-tube)'}\tconfig={r.config or '(automatic)'}"
              f"\toptions={shlex.join(r.options)}{extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
