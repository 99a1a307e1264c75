#!/usr/bin/env python3
"""Experiment files end to end (docs/experiments.md), through the `cranelab` binary.

  runners     `simulate --experiment` (free-running) and `run --experiment --backend sim`
              (the 1 kHz loop) give the same sequence of step events, at the same times
              relative to the experiment's start within one step (1 ms), when the real-time
              run had no overrun (else within 1 ms plus 5 ms per overrun, said in the output);
              both side files carry the same events; the push shows in the recording.
  examples    every file in resources/experiments/ loads and runs to its end offline.
  refusals    a simulator-only step on a serial backend is refused before the run, naming the
              step; bad files are refused with the file, step, kind and field; simulate's
              crane options are refused with --experiment; an unwritable --out leaves nothing.

usage: experiment_test.py TEST --cranelab CRANELAB --source SOURCE_DIR
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile

FAILURES = []


def check(name, ok, detail=""):
    print(("ok: " if ok else "FAIL: ") + name + (" (" + detail + ")" if detail else ""))
    if not ok:
        FAILURES.append(name)


def run(cranelab, args, timeout=240):
    p = subprocess.run([cranelab] + args, capture_output=True, text=True, timeout=timeout,
                       env=dict(os.environ, CRANELAB_RECORDINGS_DIR=tempfile.gettempdir()))
    return p.returncode, p.stdout, p.stderr


def step_events(side_path):
    with open(side_path) as f:
        side = json.load(f)
    events = [e for e in side.get("events", []) if "kind" in e]
    return side, events


def relative(events):
    """(event, step, kind, repetition, outcome) and t - t(experiment_start)."""
    t0 = next(e["t"] for e in events if e["event"] == "experiment_start")
    return [((e["event"], e.get("step"), e["kind"], e.get("repetition"), e.get("outcome")),
             e["t"] - t0) for e in events]


def test_runners(a, work):
    protocol = os.path.join(a.source, "tests/cli/experiments/short-protocol.json")
    offline_csv, live_csv = os.path.join(work, "offline.csv"), os.path.join(work, "live.csv")
    rc, out, err = run(a.cranelab, ["simulate", "--experiment", protocol, "--out", offline_csv])
    check("simulate --experiment exits 0", rc == 0, "exit %d: %s" % (rc, err.strip()))
    check("simulate prints the experiment's end", "experiment: done at t" in out)
    rc, out_live, err = run(a.cranelab, ["run", "--backend", "sim", "--experiment", protocol,
                                         "--record", live_csv, "--priority", "50"])
    check("run --experiment --backend sim exits 0", rc == 0, "exit %d: %s" % (rc, err.strip()))
    m = re.search(r"(\d+) overruns", out_live)
    overruns = int(m.group(1)) if m else 0
    tolerance = 0.001 + 0.005 * overruns + 1e-9
    if overruns:
        print("note: the real-time run had %d overrun(s): times compared within %.0f ms"
              % (overruns, tolerance * 1000))
    _, offline = step_events(os.path.join(work, "offline.json"))
    side, live = step_events(os.path.join(work, "live.json"))
    a_rel, b_rel = relative(offline), relative(live)
    check("both runners give the same sequence of events", [k for k, _ in a_rel] == [k for k, _ in b_rel],
          "%d and %d events" % (len(a_rel), len(b_rel)))
    worst = max((abs(x[1] - y[1]) for x, y in zip(a_rel, b_rel)), default=float("inf"))
    check("... at the same times from the experiment's start", worst <= tolerance,
          "largest difference %.4f s" % worst)
    kinds = {e["kind"] for e in offline}
    check("the events name every kind of step run", {"controller", "move", "settle", "push", "wait",
                                                     "mark", "experiment"} <= kinds, str(sorted(kinds)))
    check("every step start has an end", sum(e["event"] == "step_start" for e in offline)
          == sum(e["event"] == "step_end" for e in offline))
    marks = [e for e in offline if e["kind"] == "mark" and e["event"] == "step_end"]
    check("a repeated step keeps its file index, with its pass", [(e["step"], e["repetition"], e["label"])
          for e in marks] == [(6, 0, "tick"), (6, 1, "tick")], str(marks))
    check("the side file names the experiment", side.get("experiment", {}).get("steps") == 12 and
          side["experiment"]["file"] == protocol, str(side.get("experiment")))
    check_push_in_recording(offline_csv, offline)


def check_push_in_recording(csv_path, events):
    """The payload's swing rate jumps by the pushed 20 deg/s at the push (not before)."""
    t_push = next(e["t"] for e in events if e["kind"] == "push" and e["event"] == "step_start")
    rows = list(csv.DictReader(open(csv_path)))
    by_t = {round(float(r["t"]), 3): r for r in rows}
    before = max(abs(float(by_t[round(t_push - 0.001 * k, 3)]["alpha_dot"])) for k in range(1, 200))
    after = max(abs(float(by_t[round(t_push + 0.001 * k, 3)]["alpha_dot"])) for k in range(1, 200))
    check("the push shows in the recording: alpha' jumps at the push",
          before < math.radians(5) and after > math.radians(12),
          "max |alpha'| %.1f deg/s before, %.1f deg/s after" % (math.degrees(before), math.degrees(after)))


def schema_errors(value, schema, defs, at="$"):
    """The few JSON Schema keywords resources/experiments/experiment.schema.json uses (no
    python3-jsonschema on a fresh machine): a list of what does not match."""
    if "$ref" in schema:
        return schema_errors(value, defs[schema["$ref"].split("/")[-1]], defs, at)
    if "oneOf" in schema:
        matching = [s for s in schema["oneOf"] if not schema_errors(value, s, defs, at)]
        return [] if len(matching) == 1 else ["%s matches %d of oneOf" % (at, len(matching))]
    types = {"object": dict, "array": list, "string": str, "boolean": bool}
    t = schema.get("type")
    if t in types and not isinstance(value, types[t]):
        return ["%s is not a %s" % (at, t)]
    if t in ("number", "integer") and (isinstance(value, bool) or not isinstance(value, (int, float))
                                       or (t == "integer" and value != int(value))):
        return ["%s is not a %s" % (at, t)]
    errors = []
    if "const" in schema and value != schema["const"]:
        errors.append("%s is not %r" % (at, schema["const"]))
    if "enum" in schema and value not in schema["enum"]:
        errors.append("%s is not one of %s" % (at, schema["enum"]))
    for key, test in (("minimum", lambda v, b: v >= b), ("maximum", lambda v, b: v <= b),
                      ("exclusiveMinimum", lambda v, b: v > b)):
        if key in schema and isinstance(value, (int, float)) and not test(value, schema[key]):
            errors.append("%s breaks %s %s" % (at, key, schema[key]))
    for key, test in (("minLength", lambda n, b: n >= b), ("maxLength", lambda n, b: n <= b),
                      ("minItems", lambda n, b: n >= b), ("maxItems", lambda n, b: n <= b)):
        if key in schema and not test(len(value), schema[key]):
            errors.append("%s breaks %s %s" % (at, key, schema[key]))
    if isinstance(value, dict):
        props = schema.get("properties", {})
        errors += ["%s lacks %s" % (at, k) for k in schema.get("required", []) if k not in value]
        if schema.get("additionalProperties") is False:
            errors += ["%s has %s" % (at, k) for k in value if k not in props]
        for k, v in value.items():
            if k in props:
                errors += schema_errors(v, props[k], defs, at + "." + k)
    if isinstance(value, list) and "items" in schema:
        for i, v in enumerate(value):
            errors += schema_errors(v, schema["items"], defs, "%s[%d]" % (at, i))
    return errors


def test_examples(a, work):
    folder = os.path.join(a.source, "resources/experiments")
    files = sorted(f for f in os.listdir(folder) if f.endswith(".json") and "schema" not in f)
    check("three example experiments are shipped", len(files) >= 3, str(files))
    with open(os.path.join(folder, "experiment.schema.json")) as f:
        schema = json.load(f)
    protocol = os.path.join(a.source, "tests/cli/experiments/short-protocol.json")
    for path in [os.path.join(folder, n) for n in files] + [protocol]:
        with open(path) as f:
            errors = schema_errors(json.load(f), schema, schema["$defs"])
        check("%s matches the schema" % os.path.basename(path), not errors, "; ".join(errors[:3]))
    for bad in ({"format": "cranelab-experiment", "version": 1, "steps": [{"jump": {}}]},
                {"format": "cranelab-experiment", "version": 1, "steps": [{"move": {"x_m": 2, "theta_deg": 0}}]},
                {"format": "cranelab-experiment", "version": 1, "steps": [{"repeat": 1.5, "steps": [{"mark": "a"}]}]},
                {"format": "cranelab-experiment", "version": 2, "steps": [{"mark": "a"}]}):
        errors = schema_errors(bad, schema, schema["$defs"])
        rc, _, err = run(a.cranelab, ["simulate", "--experiment", write(work, "bad.json", bad)])
        check("the schema and cranelab both refuse %s" % json.dumps(bad["steps"][0]),
              errors and rc == 2, "schema: %s; cranelab: exit %d %s" % (errors[:1], rc, err.strip()))
    for name in files:
        out_csv = os.path.join(work, name.replace(".json", ".csv"))
        rc, out, err = run(a.cranelab, ["simulate", "--experiment", os.path.join(folder, name),
                                        "--out", out_csv])
        check("example %s runs to its end" % name, rc == 0 and "experiment: done" in out,
              "exit %d: %s" % (rc, (err or out[-300:]).strip()))
        if name == "paper-study.json" and rc == 0:
            check_paper_study(out_csv.replace(".csv", ".json"))


def check_paper_study(side_path):
    """The paper's argument on its own protocol: under friction the ISMC settles after every
    move, the SMC (steady-state error) never does (docs/experiments.md)."""
    _, events = step_events(side_path)
    outcomes, law = {"smc": [], "ismc": []}, None
    for e in events:
        if e["kind"] == "mark" and e["event"] == "step_end":
            law = e["label"].split()[0]
        if e["kind"] == "settle" and e["event"] == "step_end":
            outcomes[law].append(e["outcome"])
    check("paper study: every ISMC settle step is done", outcomes["ismc"] == ["done"] * 4,
          str(outcomes["ismc"]))
    check("paper study: every SMC settle step times out", outcomes["smc"] == ["timeout"] * 4,
          str(outcomes["smc"]))


def write(work, name, obj):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(obj if isinstance(obj, str) else json.dumps(obj))
    return path


def test_refusals(a, work):
    protocol = os.path.join(a.source, "tests/cli/experiments/short-protocol.json")
    rc, _, err = run(a.cranelab, ["run", "--backend", "serial:/dev/ttyNONE", "--experiment", protocol])
    check("a simulator-only step on a serial crane is refused before the run", rc == 2 and
          "step 3 (push) acts on the simulated crane only; it cannot run on serial:/dev/ttyNONE" in err,
          "exit %d: %s" % (rc, err.strip()))
    head = {"format": "cranelab-experiment", "version": 1}
    cases = [
        ("version", dict(head, version=2, steps=[{"mark": "a"}]), "field 'version' must be 1"),
        ("format", {"version": 1, "steps": [{"mark": "a"}]}, "field 'format' must be \"cranelab-experiment\""),
        ("no steps", dict(head, steps=[]), "field 'steps' must be a non-empty array"),
        ("two kinds", dict(head, steps=[{"mark": "a", "wait": {"s": 1}}]),
         "step 0 must have exactly one of"),
        ("unknown kind", dict(head, steps=[{"jump": {}}]), "step 0 must have exactly one of"),
        ("missing field", dict(head, steps=[{"mark": "a"}, {"move": {"x_m": 0.3}}]),
         "step 1 (move): field 'theta_deg' is missing (degrees in [-180, 180])"),
        ("out of range", dict(head, steps=[{"move": {"x_m": 2, "theta_deg": 0}}]),
         "step 0 (move): field 'x_m' must be metres in [0, 1], not 2"),
        ("wrong type", dict(head, steps=[{"wait": {"s": "five"}}]),
         "step 0 (wait): field 's' must be seconds in [0, 86400], not a string"),
        ("unknown field", dict(head, steps=[{"wait": {"s": 1, "ms": 3}}]),
         "step 0 (wait): unknown field 'ms'"),
        ("nested", dict(head, steps=[{"mark": "a"}, {"repeat": 2, "steps": [{"mark": "b"},
                                                                          {"push": {"axis": "gamma", "rate_deg_s": 1}}]}]),
         "step 3 (push): field 'axis' must be one of alpha, beta, not 'gamma'"),
        ("controller", dict(head, steps=[{"controller": "mpc"}]), "step 0 (controller): 'controller' must be one of"),
        ("parameter", dict(head, steps=[{"controller": {"name": "smc", "set": {"gamma": 1}}}]),
         "step 0 (controller): field 'set': 'gamma' is not a parameter of smc"),
        ("settle", dict(head, steps=[{"settle": {"on_timeout": "retry"}}]),
         "step 0 (settle): field 'on_timeout' must be one of abort, continue, not 'retry'"),
        ("not JSON", "{\"format\": ", "not valid JSON"),
    ]
    for name, content, expected in cases:
        path = write(work, "bad-%s.json" % name.replace(" ", "-"), content)
        rc, _, err = run(a.cranelab, ["simulate", "--experiment", path])
        check("bad file (%s) is refused naming it" % name, rc == 2 and expected in err and path in err,
              "exit %d: %s" % (rc, err.strip()))
    rc, _, err = run(a.cranelab, ["simulate", "--experiment", protocol, "--plant", "lagrange"])
    check("simulate's crane options are refused with --experiment", rc == 2 and
          "--plant cannot be used with --experiment" in err, err.strip())
    for flag in (["--backend", "serial:/dev/ttyS0"], ["--priority", "50"], ["--record", "x.csv"]):
        rc, _, err = run(a.cranelab, ["simulate", "--experiment", protocol] + flag)
        check("simulate --experiment refuses %s (a free-running loop never drives a crane)" % flag[0],
              rc == 2 and "%s cannot be used with --experiment" % flag[0] in err, err.strip())
    rc, _, err = run(a.cranelab, ["simulate", "--experiment", protocol, "--out", "/nonexistent-dir/x.csv"])
    check("an unwritable --out is refused before the run", rc == 2 and "cannot write" in err and
          not os.path.exists("/nonexistent-dir"), err.strip())


def main():
    p = argparse.ArgumentParser()
    p.add_argument("test", choices=["runners", "examples", "refusals"])
    p.add_argument("--cranelab", required=True)
    p.add_argument("--source", required=True)
    a = p.parse_args()
    with tempfile.TemporaryDirectory(prefix="cranelab-exp-") as work:
        {"runners": test_runners, "examples": test_examples, "refusals": test_refusals}[a.test](a, work)
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
