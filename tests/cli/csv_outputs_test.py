#!/usr/bin/env python3
"""Every CSV bushing-cli writes, read as other programs read it.

Each file is read with Python's csv module and, where pandas is installed, with
pandas.read_csv and its defaults: the first line is the header, each cell a column's name
with its unit in brackets ("time [s]", "torque [N*mm]"), no comment line above it, and
every row below it numbers (the curve file's label cells excepted).

usage: csv_outputs_test.py BUSHING_CLI SCRATCH_DIR

synthesize is left out on purpose: it writes example files in the layouts of rig software
(a "# SYNTHETIC" marker line, semicolons, kN) for the importer to be tried on, not output
for other programs.
"""
import csv
import io
import os
import subprocess
import sys

CLI, SCRATCH = sys.argv[1], sys.argv[2]
os.makedirs(SCRATCH, exist_ok=True)

RECORD_X = ["time [s]", "displacement [mm]", "force [N]"]
RECORD_ROT = ["time [s]", "angle [deg]", "torque [N*mm]"]
SWEEP_X = ["amplitude [mm]", "frequency [Hz]", "k_dyn [N/mm]", "loss_angle [deg]"]
SWEEP_ROT = ["amplitude [deg]", "frequency [Hz]", "k_dyn [N*mm/deg]", "loss_angle [deg]"]
CURVES = ["curve", "x_label", "y_label", "x", "y"]

failures = []


def run(*args):
    r = subprocess.run([CLI, *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"bushing-cli {' '.join(args)}: exit {r.returncode}\n{r.stderr}")
    return r.stdout


def path(name):
    return os.path.join(SCRATCH, name)


def check(what, text, header, text_columns=()):
    """The header cells exactly `header`, every other cell a number."""
    rows = list(csv.reader(io.StringIO(text)))
    if not rows or rows[0] != header:
        failures.append(f"{what}: header {rows[0] if rows else None}, expected {header}")
        return
    if len(rows) < 3:
        failures.append(f"{what}: {len(rows) - 1} data rows")
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            failures.append(f"{what}:{i}: {len(row)} cells, the header has {len(header)}")
            return
        for name, cell in zip(header, row):
            if name in text_columns:
                continue
            try:
                float(cell)
            except ValueError:
                failures.append(f"{what}:{i}: {name} = {cell!r} is not a number")
                return
    for name in text_columns:  # label cells name their unit in brackets
        for row in rows[1:]:
            cell = row[header.index(name)]
            if name.endswith("_label") and not (cell.endswith("]") and " [" in cell):
                failures.append(f"{what}: {name} {cell!r} names no unit")
                return
    if pandas is not None:
        frame = pandas.read_csv(io.StringIO(text))
        if list(frame.columns) != header:
            failures.append(f"{what}: pandas reads the columns {list(frame.columns)}")
        if len(frame) != len(rows) - 1:
            failures.append(f"{what}: pandas reads {len(frame)} rows, csv {len(rows) - 1}")


try:
    import pandas
except ImportError:
    pandas = None
    print("pandas is not installed: the csv module's reading only, pandas.read_csv skipped")

design = path("design.json")
with open(design, "w") as f:
    f.write(run("new"))

files = []  # (what, text, header, label columns)
for direction, record, sweep in (("x", RECORD_X, SWEEP_X), ("rz", RECORD_ROT, SWEEP_ROT)):
    d = ["--direction", direction]
    loop = path(f"loop-{direction}.csv")
    run("loop", design, *d, "--amplitude", "0.5", "--frequency", "15", "--points", "64",
        "--out", loop)
    files.append((f"loop --direction {direction} --out FILE", open(loop).read(), record, ()))
    files.append((f"loop --direction {direction} (stdout)",
                  run("loop", design, *d, "--amplitude", "0.5", "--frequency", "15",
                      "--points", "64"), record, ()))
    sw = path(f"sweep-{direction}.csv")
    run("sweep", design, *d, "--amplitude", "0.5", "--fmin", "0.1", "--fmax", "100",
        "--points", "5", "--out", sw)
    files.append((f"sweep --direction {direction}", open(sw).read(), sweep, ()))
    files.append((f"sweep --direction {direction} --method time (stdout)",
                  run("sweep", design, *d, "--amplitude", "0.5", "--fmin", "1", "--fmax", "10",
                      "--points", "3", "--method", "time", "--out", "-"), sweep, ()))
    sim = path(f"simulate-{direction}.csv")
    run("simulate", design, *d, "--input", loop, "--out", sim)
    files.append((f"simulate --direction {direction}", open(sim).read(), record, ()))
    rec = path(f"runin-{direction}.csv")
    run("runin", design, *d, "--cycles", "2", "--out", rec)
    files.append((f"runin --direction {direction} --out FILE", open(rec).read(), record, ()))
    files.append((f"runin --direction {direction} --out - (stdout)",
                  run("runin", design, *d, "--cycles", "2", "--out", "-"), record, ()))
files.append(("export --format csv", run("export", design, "--format", "csv", "--out", "-"),
              CURVES, ("curve", "x_label", "y_label")))

for what, text, header, labels in files:
    check(what, text, header, labels)
    print(f"read: {what}: {text.splitlines()[0] if text else '(empty)'}")

if failures:
    print("\n".join(failures), file=sys.stderr)
    sys.exit(1)
print(f"{len(files)} CSV outputs read with the csv module"
      + (" and pandas" if pandas is not None else ""))
