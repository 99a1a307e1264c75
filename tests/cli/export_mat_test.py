#!/usr/bin/env python3
"""`cranelab export --to mat` end to end, read back with SciPy (an independent MAT reader).

A `cranelab simulate --out` CSV and a hand-written recording (text columns, a side file with
nested objects, an events array, booleans, null, non-ASCII text) are exported; every column
of the .mat must equal the CSV's cells as printed (float(text), bit for bit), the text
columns their texts, `metadata` the side file. Then the failures: an unwritable --out folder,
a full disk (a file size limit), a bad CSV (an existing .mat stays as it was, no .partial
is left), a missing CSV, `--to csv`, no --to, --out naming the CSV itself.

usage: export_mat_test.py PATH/TO/cranelab   (needs python3-scipy)
"""
import json
import math
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile

try:
    import numpy as np
    import scipy.io
except ImportError as e:
    sys.exit(f"export_mat_test: needs python3-numpy and python3-scipy ({e}); ./setup.sh installs them")

BIN = sys.argv[1]
WORK = tempfile.mkdtemp(prefix="cranelab-export-")
failures = []
passes = 0


def check(ok, what):
    global passes
    if ok:
        passes += 1
    else:
        failures.append(what)
        print("FAIL:", what)


def run(*args, file_limit_bytes=None):
    """Runs cranelab; returns (status, stdout, stderr)."""

    def limit():
        # A full disk, as tests/integrity does it: writes past the limit fail with EFBIG.
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (file_limit_bytes, file_limit_bytes))

    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=120,
                       preexec_fn=limit if file_limit_bytes else None)
    return p.returncode, p.stdout, p.stderr


def path(name):
    return os.path.join(WORK, name)


def write(name, text):
    with open(path(name), "w", encoding="utf-8") as f:
        f.write(text)
    return path(name)


def read_csv(csv):
    with open(csv, encoding="utf-8") as f:
        lines = f.read().splitlines()
    names = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:] if line]
    return names, {n: [r[i] for r in rows] for i, n in enumerate(names)}


def text_of(cell):
    """A cell's char row as SciPy gives it: array(['none']), or an empty array for ''."""
    return "" if cell.size == 0 else str(cell.reshape(-1)[0])


def check_columns(csv, mat_file, text_columns=(), renamed=None):
    renamed = renamed or {}
    names, cells = read_csv(csv)
    mat = scipy.io.loadmat(mat_file)
    for name in names:
        var = renamed.get(name, name)
        if var not in mat:
            check(False, f"{mat_file}: no variable {var} for column {name}")
            continue
        got = mat[var]
        n = len(cells[name])
        check(got.shape == (n, 1), f"{mat_file}: {var} is {got.shape}, expected ({n}, 1)")
        if name in text_columns:
            check(got.dtype == object, f"{mat_file}: {var} is {got.dtype}, expected a cell")
            texts = [text_of(c) for c in got.reshape(-1)]
            check(texts == cells[name], f"{mat_file}: {var} texts differ from the CSV")
        else:
            want = np.array([float(c) for c in cells[name]])
            check(got.dtype == np.float64, f"{mat_file}: {var} is {got.dtype}, expected double")
            same = np.array_equal(got.reshape(-1), want, equal_nan=True)
            check(same, f"{mat_file}: {var} differs from the CSV's printed values")
    expected = {renamed.get(n, n) for n in names} | {"metadata"}
    variables = {k for k in mat if not k.startswith("__")}
    check(variables == expected, f"{mat_file}: variables {sorted(variables ^ expected)} unexpected or missing")
    return mat


# --- 1. a simulation's CSV: its side file, then without it (metadata an empty struct) ---------
sim_csv = path("T.csv")
status, out, err = run("simulate", "--duration", "2", "--out", sim_csv)
check(status == 0, f"simulate: exit {status}: {err}")
status, out, err = run("export", sim_csv, "--to", "mat")
check(status == 0 and err == "", f"export T.csv with its side file: exit {status}: {err}")
sim_side = scipy.io.loadmat(path("T.mat"), simplify_cells=True)["metadata"]
check(sim_side["backend"] == "offline" and sim_side["samples"] == 2001,
      f"the simulation's side file is not the metadata: {sim_side!r}")
os.remove(path("T.json"))
status, out, err = run("export", sim_csv, "--to", "mat")
check(status == 0 and err == "", f"export T.csv: exit {status}: {err}")
check(f"wrote '{path('T.mat')}': 15 columns of 2001 rows" in out, f"export T.csv said: {out}")
check("no side file" in out, f"export T.csv did not say there is no side file: {out}")
mat = check_columns(sim_csv, path("T.mat"))
check(mat["metadata"].shape == (1, 1) and mat["metadata"].dtype.names is None,
      f"metadata of a CSV without side file is not an empty struct: {mat['metadata']!r}")
check(mat["__header__"].startswith(b"MATLAB 5.0 MAT-file, Created by: CraneLab"),
      f"header: {mat['__header__']!r}")
check(mat["__version__"] == "1.0", f"not a MAT version 5 file: {mat['__version__']}")

# --- 2. a hand-written recording with text columns and a side file ---------------------------
header = ("t,x,theta,alpha,beta,x_dot,theta_dot,alpha_dot,beta_dot,F_x,F_theta,U_x,U_theta,"
          "diag_1,diag_2,loop_period_us,fault,fresh,controller,x_ref,theta_ref")
rows = [
    "0.000000,0.05,0,0,0,0,0,0,0,0,0,0,0,0,0,1000.2,none,1,ismc,0.3,2.35619449",
    "0.001000,0.0500123456,1.23456789e-05,-0.000123,4.5e-07,0.0123,-1.5,2,3,12.5,-3.25,0.123456789,-1,0.5,0.25,999.8,none,1,ismc,0.3,2.35619449",
    "0.002000,0.0500246913,nan,inf,-inf,1e-300,-0,0,0,0,0,0,0,0,0,1003.1,sensor_timeout,0,ismc,0.3,2.35619449",
    "0.003000,0.05,0,0,0,0,0,0,0,0,0,0,0,0,0,998,emergency_stop,1,smc,0.3,2.35619449",
]
rec_csv = write("run-20261216-101500-simulator.csv", header + "\n" + "\n".join(rows) + "\n")
side = {
    "software": "CraneLab", "version": "0.1.0", "backend": "simulator",
    "parameters": {"controller": "ismc", "xd_m": 0.3,
                   "gains": {"lambda1": [4, 0.6], "K": [0.0425, 0.1153], "anti_windup": True},
                   "limits": {"x_min_m": 0.02, "x_max_m": 0.55}},
    "diagnostics": {"ismc": ["s_1", "s_2"], "none": ["unused", "unused"]},
    "events": [{"t_s": 0.5, "event": "parameters", "detail": {"epsilon": 0.5}},
               {"t_s": 1.25, "event": "parameters", "detail": {"epsilon": 1.0}}],
    "end": "run ended", "samples": 4, "write_failed": False, "fault": None,
    "note": "Ω ±5 µm", "empty_text": "", "empty_list": [], "flags": [True, False],
    "mixed": [1, "a"], "with_null": [1, None, 3],
}
write("run-20261216-101500-simulator.json", json.dumps(side, ensure_ascii=False, indent=2))
rec_mat = path("recording export.mat")  # a space in the name; --out elsewhere than the CSV
status, out, err = run("export", rec_csv, "--to", "mat", "--out", rec_mat)
check(status == 0 and err == "", f"export recording: exit {status}: {err}")
check("metadata from" in out, f"export recording said: {out}")
check_columns(rec_csv, rec_mat, text_columns=("fault", "controller"))

m = scipy.io.loadmat(rec_mat, simplify_cells=True)["metadata"]
check(m["software"] == "CraneLab" and m["backend"] == "simulator", f"metadata strings: {m}")
check(m["parameters"]["controller"] == "ismc", "nested struct parameters.controller")
check(m["parameters"]["xd_m"] == 0.3, "nested number parameters.xd_m")
gains = m["parameters"]["gains"]
check(np.array_equal(gains["lambda1"], [4, 0.6]), f"numeric array lambda1: {gains['lambda1']!r}")
check(np.array_equal(gains["K"], [0.0425, 0.1153]), f"numeric array K: {gains['K']!r}")
check(gains["anti_windup"] == 1, "boolean anti_windup")
check(m["parameters"]["limits"]["x_max_m"] == 0.55, "doubly nested limits.x_max_m")
check(list(m["diagnostics"]["ismc"]) == ["s_1", "s_2"], f"array of strings: {m['diagnostics']!r}")
events = m["events"]
check(len(events) == 2, f"events: {events!r}")
check(events[1]["t_s"] == 1.25 and events[1]["event"] == "parameters"
      and events[1]["detail"]["epsilon"] == 1.0, f"events[1]: {events[1]!r}")
check("xEnd" in m and m["xEnd"] == "run ended", "the key 'end' (a MATLAB keyword) as xEnd")
check(m["samples"] == 4 and m["write_failed"] == 0, "numbers and booleans at the top")
check(np.size(m["empty_text"]) == 0, f"empty text: {m['empty_text']!r}")
# char is UTF-16 (miUINT16), as MATLAB keeps it; SciPy takes such data for 8-bit text unless
# told otherwise (docs/runtime.md): every text the program writes is ASCII, a note may not be.
utf16 = scipy.io.loadmat(rec_mat, simplify_cells=True, uint16_codec="utf-16-le")["metadata"]
check(utf16["note"] == "Ω ±5 µm", f"non-ASCII text: {utf16['note']!r}")
check(np.size(m["empty_list"]) == 0 and np.size(m["fault"]) == 0, "[] and null are []")
check(list(m["flags"]) == [1, 0], f"array of booleans: {m['flags']!r}")
check(list(m["mixed"]) == [1, "a"], f"mixed array as a cell: {m['mixed']!r}")
with_null = m["with_null"]
check(with_null[0] == 1 and math.isnan(with_null[1]) and with_null[2] == 3, "null in numbers is NaN")

# Without simplification: the layout MATLAB sees.
raw = scipy.io.loadmat(rec_mat)
meta = raw["metadata"]
check(meta.shape == (1, 1) and meta.dtype.names is not None, "metadata is a 1×1 struct")
ev = meta["events"][0, 0]
check(ev.shape == (2, 1) and ev.dtype.names == ("detail", "event", "t_s"),
      f"events with the same keys are a 2×1 struct array: {ev.shape} {ev.dtype.names}")
check(raw["fault"].shape == (4, 1) and text_of(raw["fault"][2, 0]) == "sensor_timeout",
      "fault is a 4×1 cell of char")
check(meta["write_failed"][0, 0].dtype == np.uint8, "a boolean is a logical (uint8 in SciPy)")

# --- 3. names that are not MATLAB identifiers; events of different shapes (a cell) ---------
odd_csv = write("odd.csv", "t,1st,end,metadata,F x,fault\n0,1,2,3,4,none\n0.5,5,6,7,8,\n")
write("odd.json", json.dumps({"events": [{"t_s": 1, "event": "start"},
                                        {"t_s": 2, "event": "parameters", "detail": {"K": [1, 2]}}],
                              "2nd": 1}))
status, out, err = run("export", odd_csv, "--to", "mat")
check(status == 0, f"export odd.csv: exit {status}: {err}")
renamed = {"1st": "x1st", "end": "xEnd", "metadata": "metadata_1", "F x": "F_x"}
for column, var in renamed.items():
    check(f"column '{column}' is the variable '{var}'" in out, f"no note of {column} -> {var}: {out}")
odd = check_columns(odd_csv, path("odd.mat"), text_columns=("fault",), renamed=renamed)
oev = odd["metadata"]["events"][0, 0]
check(oev.dtype == object and oev.shape == (2, 1), f"events of different keys are a 2×1 cell: {oev!r}")
check("x2nd" in odd["metadata"].dtype.names, "the key '2nd' as x2nd")

# --- 4. a recording in progress: a torn last line is dropped, with a warning -----------------
live_csv = write("live.csv", header + "\n" + rows[0] + "\n" + rows[1][:40])
write("live.json", json.dumps({"recording": "in progress"}))
status, out, err = run("export", live_csv, "--to", "mat")
check(status == 0 and "warning:" in err and "torn last row, dropped" in err,
      f"torn last line: exit {status}: {err}")
check(scipy.io.loadmat(path("live.mat"))["t"].shape == (1, 1), "the torn row was not dropped")

# --- 5. failures: exit 2, a message, nothing written, an existing .mat untouched ------------
def no_partial(target):
    return not os.path.exists(target + ".partial")


missing_folder = path("no/such/folder/x.mat")
status, out, err = run("export", sim_csv, "--to", "mat", "--out", missing_folder)
check(status == 2 and f"cranelab export: cannot write '{missing_folder}': No such file or directory" in err,
      f"missing --out folder: exit {status}: {err}")
check(not os.path.exists(missing_folder), "a file appeared in a missing folder")

under_file = os.path.join(sim_csv, "x.mat")  # a "folder" that is a file
status, out, err = run("export", sim_csv, "--to", "mat", "--out", under_file)
check(status == 2 and f"cannot write '{under_file}': Not a directory" in err,
      f"--out under a file: exit {status}: {err}")

if os.geteuid() != 0:  # root writes into a read-only folder anyway
    locked = path("locked")
    os.mkdir(locked, 0o555)
    target = os.path.join(locked, "x.mat")
    status, out, err = run("export", sim_csv, "--to", "mat", "--out", target)
    check(status == 2 and f"cannot write '{target}': Permission denied" in err,
          f"read-only --out folder: exit {status}: {err}")
    check(os.listdir(locked) == [], "a file appeared in a read-only folder")

old = b"the previous export\n"
full = path("full.mat")
with open(full, "wb") as f:
    f.write(old)
status, out, err = run("export", sim_csv, "--to", "mat", "--out", full, file_limit_bytes=64 * 1024)
check(status == 2 and f"cranelab export: cannot write '{full}': File too large" in err,
      f"full disk: exit {status}: {err}")
check(open(full, "rb").read() == old and no_partial(full), "a full disk changed the existing .mat")

bad_csv = write("bad.csv", "t,x\n0,1\n0.001\n")
with open(path("bad.mat"), "wb") as f:
    f.write(old)
status, out, err = run("export", bad_csv, "--to", "mat")
check(status == 2 and f"'{bad_csv}' line 3: expected 2 cells (one per column of the header), got 1" in err,
      f"ragged CSV: exit {status}: {err}")
check(open(path("bad.mat"), "rb").read() == old and no_partial(path("bad.mat")),
      "a bad CSV changed the existing .mat")

missing_csv = path("missing.csv")
status, out, err = run("export", missing_csv, "--to", "mat")
check(status == 2 and f"cannot read '{missing_csv}': No such file or directory" in err,
      f"missing CSV: exit {status}: {err}")
check(not os.path.exists(path("missing.mat")), "a missing CSV left a .mat")

for args, message in [
    ((sim_csv, "--to", "csv"), "--to expects one of mat, got 'csv'"),
    ((sim_csv,), "--to is required"),
    (("--to", "mat"), "expected the CSV file to export"),
    ((sim_csv, sim_csv, "--to", "mat"), "expected one CSV file"),
    ((sim_csv, "--to", "mat", "--out", sim_csv), "is the recording itself"),
    ((sim_csv, "--to", "mat", "--bogus"), "unknown option '--bogus' for 'export'"),
]:
    before = open(sim_csv, "rb").read()
    status, out, err = run("export", *args)
    check(status == 2 and f"cranelab export: " in err and message in err,
          f"export {' '.join(args)}: exit {status} (want 2 and '{message}'): {err}")
    check(open(sim_csv, "rb").read() == before, f"export {' '.join(args)} changed the CSV")

status, out, err = run("export", "--help")
check(status == 0 and out.startswith("usage: cranelab export FILE.csv --to mat"), f"--help: {out}")
status, out, err = run("exprot")
check(status == 2 and "expected gui, simulate, run, params, compare, export," in err,
      f"unknown command message lacks export: {err}")

shutil.rmtree(WORK, ignore_errors=True)
print(f"export_mat_test: {passes} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
