"""The table of bad inputs of the CLI fuzz test, its in-process runner and its tally.

Every entry runs ``pigfem.cli.main(argv)`` in this process with stdout and stderr captured
and a time limit (SIGALRM). Outcomes:

- ``clean``: exit 2 and exactly one line on stderr, no traceback;
- ``traceback``: an exception other than argparse's ``SystemExit`` left ``main``;
- ``hang``: the time limit passed;
- ``nonsense``: exit 0 (or another code than 2) for an input that must be refused, or more
  than one stderr line, or a ``--json`` result with a non-finite number or a negative
  force, friction or count.

``python tests/cli/fuzz_inputs.py`` prints the tally over the whole table (run from the
repository root); the test module runs the same table.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import signal
import sys
import tempfile
import warnings
from dataclasses import dataclass
from pathlib import Path

#: values every numeric flag must refuse: not a number, not finite, or absurdly large
BAD_NUMBERS = ("nan", "inf", "-inf", "abc", "1e300", "-1e300", "")
#: the values of BAD_NUMBERS that no parser may let through to a model
BAD_PARSE = ("nan", "inf", "-inf", "abc", "")
#: seconds one bad input may take before it counts as a hang (refusals take milliseconds)
TIME_LIMIT = 30

_DISK = ["--disk", "bh-53"]
#: (base argv, numeric flags): each flag gets each of BAD_NUMBERS on top of a valid base
FLAGS = [
    (
        ["wall-force", *_DISK, "--oversize", "2", "--mu", "0.3"],
        [
            "--oversize",
            "--mu",
            "--E",
            "--nu",
            "--dp",
            "--rs",
            "--ri",
            "--thickness",
            "--clamping",
            "--chamfer",
        ],
    ),
    (["shore"], [""]),  # the positional hardness
    (
        ["mesh", "disk", *_DISK, "--no-cache"],
        ["--size", "--refine", "--rs", "--ri", "--thickness", "--clamping", "--chamfer"],
    ),
    (["mesh", "rectangle", "--length", "1", "--height", "0.1"], ["--length", "--height"]),
    (["mesh", "rectangle", "--length", "1", "--height", "0.1", "--size", "0.5"], ["--size"]),
    (
        ["mesh", "half-cylinder", "--radius", "2"],
        ["--radius", "--contact-width", "--size", "--refine"],
    ),
    (
        ["disk", *_DISK, "--oversize", "1"],
        [
            "--oversize",
            "--mu",
            "--E",
            "--nu",
            "--size",
            "--rs",
            "--ri",
            "--thickness",
            "--clamping",
            "--chamfer",
        ],
    ),
    (
        ["disk", *_DISK, "--oversize", "1", "--material", "mooney-rivlin", "--C01", "1e5"],
        ["--C10"],
    ),
    (["correction"], ["--oversize", "--size", "--workers"]),
    (["hertz"], ["--size", "--indentation"]),
    (
        ["pig", *_DISK, "--oversize", "2", "--disks", "4", "--mu", "0.3"],
        [
            "--oversize",
            "--pipe-diameter",
            "--disks",
            "--mu",
            "--E",
            "--nu",
            "--bypass-diameter",
            "--roughness",
            "--mixture-velocity",
            "--density",
            "--viscosity",
        ],
    ),
    (
        [
            "pig",
            *_DISK,
            "--oversize",
            "2",
            "--disks",
            "4",
            "--mu",
            "0.3",
            "--bypass-diameter",
            "0.02",
            "--mixture-velocity",
            "1",
        ],
        ["--bypass-length", "--deflector-diameter", "--deflector-gap"],
    ),
    (["bypass", "--velocity", "1"], ["--velocity", "--pipe-diameter", "--bypass-diameter"]),
    (
        ["bypass", "--re", "1e5"],
        [
            "--re",
            "--bypass-length",
            "--roughness",
            "--deflector-diameter",
            "--deflector-gap",
            "--density",
            "--viscosity",
        ],
    ),
    (
        ["ehl", "--speed", "1"],
        [
            "--speed",
            "--fwall",
            "--beta",
            "--wall-mu",
            "--chamfer",
            "--E",
            "--nu",
            "--ks",
            "--sigma",
            "--mu-dry",
            "--eta",
            "--dp",
            "--nodes",
        ],
    ),
    (["ehl", "--speed", "1", "--from-wall-force", "bh-53"], ["--oversize", "--wall-mu"]),
    (["stribeck", "--points", "3"], ["--speed-min", "--speed-max", "--points"]),
    (["bem", "beam"], ["--nodes"]),
    (["bem", "lubrication"], ["--nodes"]),
    (["verify", "shore_table_b1"], ["--workers"]),
    (["report", "--cases", "shore_table_b1", "--no-render"], ["--workers"]),
    (["sweep", "SPEC"], ["--workers", "--local-dask"]),
]
#: commands whose model bounds are not all in place yet: the fuzz test gives them only the
#: values that must fail while parsing (BAD_PARSE), the tally (``--all``) all of BAD_NUMBERS
OTHERS = [
    (
        ["fe-ehl", "cylinder", "--radius", "0.05", "--E", "1e7", "--load", "100", "--speed", "1"],
        [
            "--radius",
            "--E",
            "--nu",
            "--load",
            "--refine",
            "--speed",
            "--viscosity",
            "--sigma",
            "--Ks",
            "--mu-dry",
        ],
    ),
    (
        ["fe-ehl", "disk", *_DISK, "--oversize", "1", "--speed", "1"],
        [
            "--oversize",
            "--E",
            "--nu",
            "--dp",
            "--size",
            "--speed",
            "--viscosity",
            "--sigma",
            "--Ks",
            "--mu-dry",
            "--thickness",
        ],
    ),
    (
        ["buckling", *_DISK],
        ["--mu", "--E", "--nu", "--max-oversize", "--step", "--harmonics", "--size"],
    ),
]

_SPEC_OK = (
    'model = "analytical"\n[fixed]\ndisk = "bh-53"\nmu = 0.3\n[grid]\noversize_pct = [1.0]\n'
)
#: bad sweep specs by name (file contents; bytes for a binary file)
SPECS = {
    "model_list": 'model = ["analytical"]\n[grid]\noversize_pct = [1.0]\n',
    "plot_list": _SPEC_OK + '[plot]\nx = ["oversize_pct"]\n',
    "output_number": _SPEC_OK + "[output]\nfile = 5\n",
    "output_suffix": _SPEC_OK + '[output]\nfile = "out.txt"\n',
    "binary": b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe",
    "bad_toml": "model = \n",
    "mu_50": _SPEC_OK.replace("mu = 0.3", "mu = 50.0"),
    "mu_nan": _SPEC_OK.replace("mu = 0.3", "mu = nan"),
    "huge_grid": 'model = "analytical"\n[fixed]\ndisk = "bh-53"\nmu = 0.3\n[grid]\n'
    + "".join(f"{k} = {{start = 1, stop = 2, num = 1000}}\n" for k in ("oversize_pct", "E", "nu")),
    "unknown_param": _SPEC_OK + "[points]\n",
    "no_grid": 'model = "analytical"\n[fixed]\ndisk = "bh-53"\nmu = 0.3\n',
    "unknown_model": 'model = "nope"\n[grid]\noversize_pct = [1.0]\n',
    "disk_number": _SPEC_OK.replace('disk = "bh-53"', "disk = 5"),
    "axis_num_float": 'model = "analytical"\n[fixed]\ndisk = "bh-53"\nmu = 0.3\n[grid]\n'
    + "oversize_pct = {start = 1, stop = 2, num = 2.5}\n",
}

#: hand-written bad inputs of every group of the reliability review ("SPEC" is an OK spec,
#: "SPEC:name" one of SPECS, "DIR" a temporary folder, "FILE" a regular file in it)
CASES = [
    # silent wrong output
    ["wall-force", *_DISK, "--oversize", "2", "--mu", "0.9", "--dp=-1e5", "--json"],
    ["wall-force", *_DISK, "--oversize", "2", "--mu", "0.9", "--dp", "-1e5", "--json"],
    ["disk", *_DISK, "--oversize", "2", "--mu=50", "--json"],
    ["disk", *_DISK, "--oversize", "2", "--mu=1e3", "--json"],
    ["disk", *_DISK, "--oversize", "2", "--mu=1e300", "--json"],
    ["wall-force", *_DISK, "--oversize", "2", "--mu", "50", "--json"],
    ["pig", *_DISK, "--oversize", "2", "--disks", "4", "--mu", "50"],
    ["ehl", "--speed", "1", "--mu-dry", "50"],
    ["bypass", "--re", "1e300"],
    ["bypass", "--re", "1e300", "--json"],
    ["bypass", "--velocity", "1e300"],
    ["bypass", "--velocity", "1", "--viscosity", "1e300", "--json"],
    # output paths
    ["disk", *_DISK, "--oversize", "1", "--out", "FILE/x.vtu"],
    ["disk", *_DISK, "--oversize", "1", "--out", "DIR"],
    ["disk", *_DISK, "--oversize", "1", "--out", "DIR/x.txt"],
    ["mesh", "disk", *_DISK, "--out", "FILE/x.msh"],
    ["mesh", "disk", *_DISK, "--out", "DIR/x.bogus"],
    ["mesh", "disk", *_DISK, "--cache-dir", "FILE"],
    ["mesh", "rectangle", "--length", "1", "--height", "1", "--cache-dir", "FILE/sub"],
    ["stribeck", "--points", "3", "--plot", "FILE/x.png"],
    ["stribeck", "--points", "3", "--plot", "DIR/x.txt"],
    ["render", "disk", "--out", "DIR/r_noext"],
    ["render", "disk", "--out", "FILE/r.png"],
    ["report", "--cases", "shore_table_b1", "--out", "FILE"],
    ["report", "--cases", "shore_table_b1", "--out", "FILE/sub"],
    ["sweep", "SPEC", "--out", "FILE/x.csv"],
    ["sweep", "SPEC", "--out", "DIR/x.txt"],
    ["sweep", "SPEC", "--out", "DIR"],
    ["sweep", "SPEC", "--plot", "FILE/x.png"],
    ["sweep", "SPEC", "--plot", "DIR/x.txt"],
    # node counts
    ["bem", "lubrication", "--nodes", "20"],
    ["bem", "lubrication", "--nodes", "21"],
    ["bem", "lubrication", "--nodes", "22"],
    ["bem", "lubrication", "--nodes", "3000"],
    ["bem", "beam", "--nodes", "10000"],
    ["bem", "beam", "--nodes", "3"],
    # sweep specs and executors
    *[["sweep", f"SPEC:{name}"] for name in SPECS],
    ["sweep", "DIR"],
    ["sweep", "DIR/missing.toml"],
    ["sweep", "SPEC", "--scheduler", "bogus"],
    ["sweep", "SPEC", "--scheduler", "tcp://nohost"],
    ["sweep"],
    # huge values
    ["disk", *_DISK, "--thickness", "1e300", "--oversize", "1"],
    ["mesh", "disk", *_DISK, "--thickness", "1e300"],
    ["mesh", "half-cylinder", "--radius", "1e300"],
    ["bypass", "--velocity", "1", "--deflector-gap", "1e300"],
    ["pig", *_DISK, "--oversize", "2", "--disks", "4", "--ehl", "--mixture-velocity", "1e300"],
    ["ehl", "--speed", "1", "--fwall", "1e300"],
    # unbounded work
    ["disk", *_DISK, "--size", "0.0005", "--oversize", "1"],
    ["disk", *_DISK, "--size", "1e-6", "--oversize", "1"],
    ["disk", *_DISK, "--size", "0.001", "--oversize", "1", "--max-dofs", "5000"],
    ["disk", *_DISK, "--oversize", "1", "--max-dofs", "0"],
    ["ehl", "--speed", "1", "--nodes", "1000000"],
    ["stribeck", "--points", "100000"],
    ["bem", "beam", "--nodes", "100000"],
    # absurd geometry
    ["wall-force", *_DISK, "--thickness", "0.2", "--oversize", "2", "--mu", "0.3"],
    ["disk", *_DISK, "--thickness", "0.2", "--oversize", "2"],
    ["bypass", "--velocity", "1", "--deflector-diameter", "5"],
    ["bypass", "--velocity", "1", "--roughness", "1"],
    ["pig", *_DISK, "--pipe-diameter", "0.4", "--disks", "4", "--mu", "0.3"],
    ["pig", *_DISK, "--pipe-diameter", "0.1", "--disks", "4", "--mu", "0.3"],
    ["correction", "--workers", "0"],
    ["correction", "--workers", "-1"],
    # cases and names
    ["verify", "nosuchcase"],
    ["verify", "../etc/passwd"],
    ["verify", "--level", "bogus"],
    ["report", "--cases", "nosuchcase", "--no-render"],
    ["render", "nosuchscene"],
    ["bench", "nosuchbench"],
    ["wall-force", "--disk", "nosuchdisk", "--oversize", "2", "--mu", "0.3"],
    ["wall-force", "--oversize", "2", "--mu", "0.3"],
    ["disk", *_DISK, "--oversize", "1", "--material", "rubber"],
    ["disk", *_DISK, "--oversize", "3", "1"],
    ["nosuchcommand"],
    [],
]

#: valid ``--json`` commands whose every number must be finite and of its physical sign
JSON_CASES = [
    ["wall-force", *_DISK, "--oversize", "1", "2", "5", "--mu", "0.9", "--json"],
    ["wall-force", *_DISK, "--oversize", "2", "--mu", "0.9", "--dp=-1e4", "--json"],
    ["wall-force", *_DISK, "--oversize", "2", "--mu", "2", "--moving", "--json"],
    ["shore", "40", "60", "80", "--json"],
    ["pig", *_DISK, "--oversize", "2", "--disks", "4", "--mu", "0.3", "--json"],
    ["bypass", "--velocity", "0.5", "2", "--json"],
    ["ehl", "--speed", "1", "--json"],
    ["stribeck", "--points", "3", "--json"],
    ["bem", "beam", "--nodes", "60", "--json"],
    ["sweep", "--list-models", "--json"],
    [
        "pig",
        *_DISK,
        "--oversize",
        "2",
        "--disks",
        "4",
        "--ehl",
        "--mixture-velocity",
        "1",
        "--json",
    ],
    ["disk", *_DISK, "--oversize", "1", "--no-progress", "--json"],
]

#: fields of a JSON result that are physically >= 0 (besides the shared list of the library)
_EXTRA_NONNEGATIVE = ()


@dataclass(frozen=True)
class Outcome:
    argv: tuple
    code: int | None
    stdout: str
    stderr: str
    kind: str  # clean / traceback / hang / nonsense / ok
    why: str = ""


class _Hang(BaseException):
    pass


def _alarm(signum, frame):
    raise _Hang


def run(argv, time_limit: float = TIME_LIMIT) -> tuple[int | None, str, str, str]:
    """``(exit code, stdout, stderr, escaped)`` of ``pigfem.cli.main(argv)`` in-process;
    ``escaped`` names an exception that left ``main`` (``"hang"`` on the time limit)."""
    from pigfem.cli import main

    out, err = io.StringIO(), io.StringIO()
    code, escaped = None, ""
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, time_limit)
    try:
        # the filters of a plain `pigfem` process, not those of the test runner
        with (
            warnings.catch_warnings(),
            contextlib.redirect_stdout(out),
            contextlib.redirect_stderr(err),
        ):
            warnings.resetwarnings()
            warnings.simplefilter("default")
            code = main(list(argv))
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 2
    except _Hang:
        escaped = "hang"
    except BaseException as exc:  # what the fuzz test exists to find
        escaped = f"{type(exc).__name__}: {exc}"
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    return code, out.getvalue(), err.getvalue(), escaped


def bad_json(text: str) -> str:
    """Why a ``--json`` output is nonsense ("" when every number is sane)."""
    from pigfem.core.inputs import NONNEGATIVE_RESULTS

    try:
        payload = json.loads(text)  # NaN and Infinity parse: they are checked below
    except ValueError as exc:
        return f"not JSON: {exc}"
    found: list[str] = []

    def walk(obj, path: str) -> None:
        if isinstance(obj, dict):
            for k, v in obj.items():
                sub = f"{path}.{k}"
                if isinstance(v, (int, float)) and not isinstance(v, bool):
                    if not math.isfinite(v):
                        found.append(f"{sub} = {v}")
                    elif (k in NONNEGATIVE_RESULTS or k in _EXTRA_NONNEGATIVE) and v < 0:
                        found.append(f"{sub} = {v} < 0")
                else:
                    walk(v, sub)
        elif isinstance(obj, list):
            for i, v in enumerate(obj):
                if isinstance(v, float) and not math.isfinite(v):
                    found.append(f"{path}[{i}] = {v}")
                else:
                    walk(v, f"{path}[{i}]")

    walk(payload, "")
    return "; ".join(found[:3])


def classify(argv, code, stdout, stderr, escaped, must_refuse: bool = True) -> Outcome:
    """The outcome class of one run (see the module notes)."""
    lines = [ln for ln in stderr.splitlines() if ln.strip()]
    if escaped == "hang":
        return Outcome(tuple(argv), code, stdout, stderr, "hang")
    if escaped or "Traceback" in stderr:
        return Outcome(tuple(argv), code, stdout, stderr, "traceback", escaped or lines[-1])
    if "--json" in argv and code == 0:
        why = bad_json(stdout)
        if why:
            return Outcome(tuple(argv), code, stdout, stderr, "nonsense", why)
    if must_refuse:
        if code != 2:
            return Outcome(tuple(argv), code, stdout, stderr, "nonsense", f"exit {code}")
        if len(lines) != 1:
            why = f"{len(lines)} stderr lines: {' | '.join(lines[:3])}"
            return Outcome(tuple(argv), code, stdout, stderr, "nonsense", why)
        return Outcome(tuple(argv), code, stdout, stderr, "clean")
    if code != 0:
        return Outcome(tuple(argv), code, stdout, stderr, "nonsense", f"exit {code}: {stderr}")
    return Outcome(tuple(argv), code, stdout, stderr, "ok")


def generated(full: bool = False) -> list[list[str]]:
    """Every numeric flag of :data:`FLAGS` with every value of :data:`BAD_NUMBERS`, and of
    :data:`OTHERS` with :data:`BAD_PARSE` (with ``full``: all of BAD_NUMBERS)."""
    out = []
    table = [(b, f, BAD_NUMBERS) for b, f in FLAGS]
    table += [(b, f, BAD_NUMBERS if full else BAD_PARSE) for b, f in OTHERS]
    for base, flags, values in table:
        for flag in flags:
            for value in values:
                if flag == "":
                    out.append([*base, value])
                    continue
                argv = [a for a in base]
                if flag in argv:  # replace the base's own value of this flag
                    i = argv.index(flag)
                    del argv[i : i + 2]
                out.append([*argv, f"{flag}={value}"])
    return out


def materialize(argv, tmp: Path) -> list[str]:
    """``argv`` with the placeholders SPEC, SPEC:name, DIR and FILE made real in ``tmp``."""
    (tmp / "file").write_text("a regular file\n")
    out = []
    for a in argv:
        if a == "SPEC":
            p = tmp / "ok.toml"
            p.write_text(_SPEC_OK)
            a = str(p)
        elif a.startswith("SPEC:"):
            name = a[5:]
            p = tmp / f"{name}.toml"
            body = SPECS[name]
            p.write_bytes(body if isinstance(body, bytes) else body.encode())
            a = str(p)
        else:
            a = a.replace("FILE", str(tmp / "file")).replace("DIR", str(tmp))
        out.append(a)
    return out


def run_table(cases=None, json_cases=None, tmp: Path | None = None, full=False) -> list[Outcome]:
    """Run the table (default: generated + hand-written + JSON cases) in a folder."""
    import os

    cases = generated(full) + CASES if cases is None else cases
    json_cases = JSON_CASES if json_cases is None else json_cases
    with tempfile.TemporaryDirectory() as t:
        tmp = Path(t) if tmp is None else tmp
        old = os.getcwd()
        os.chdir(tmp)  # default outputs (sweep_*.csv, reports/) land here, not in the tree
        try:
            outs = [classify(a, *run(materialize(a, tmp))) for a in cases]
            outs += [classify(a, *run(materialize(a, tmp)), must_refuse=False) for a in json_cases]
        finally:
            os.chdir(old)
    return outs


def tally(outcomes) -> dict[str, int]:
    """Counts of tried, clean, traceback, hang and nonsense (and ok for valid runs)."""
    kinds = ("clean", "traceback", "hang", "nonsense", "ok")
    t = {"tried": len(outcomes)}
    t.update({k: sum(o.kind == k for o in outcomes) for k in kinds})
    return t


if __name__ == "__main__":
    outcomes = run_table(full="--all" in sys.argv)
    for o in outcomes:
        if o.kind not in ("clean", "ok"):
            print(f"{o.kind:9s} {' '.join(o.argv)}  -> {o.why}", file=sys.stdout)
    print(json.dumps(tally(outcomes)))
