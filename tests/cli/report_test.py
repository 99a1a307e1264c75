#!/usr/bin/env python3
"""`cranelab report` end to end (docs/reproduction.md, "The report"), with no display.

Runs `QT_QPA_PLATFORM=offscreen cranelab report --out DIR` and checks: a progress line per
run; every figure as SVG and PNG (PNG: signature and 1600 x 840; SVG: the SMC and the ISMC
series by id and title, each with many points, whose values read back through the axis
ticks match the runs of `cranelab simulate`); report.html self-contained, with the claims
and a verdict each, the runs' values equal to `cranelab simulate --metrics` for every run,
the commands, the version of `cranelab --version` and the date; bad options, an unwritable
--out and a failed write of report.html (exit 2, the path and the reason named, the files
before it whole); --tables/--check on a copy of docs/reproduction.md. Prints the wall time
of the report.

usage: report_test.py --cranelab CRANELAB --source SOURCE_DIR
"""
import argparse
import csv
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

FAILURES = []
SVG_NS = "{http://www.w3.org/2000/svg}"
SIGNALS = ["x", "theta", "alpha", "beta", "fx", "ftheta"]
VARIANTS = ["eps2-coulomb", "eps0.5-coulomb", "eps2-stick-slip", "eps0.5-stick-slip"]
FIGURES = [s + "-" + v for v in VARIANTS for s in SIGNALS]
RUNS = [c + "-" + v for c in ("ismc", "smc") for v in VARIANTS]
CLAIMS = ["ismc-no-steady-state-error", "ismc-no-overshoot", "ismc-rise-time",
          "smc-wide-layer-error", "smc-narrow-layer-trade-off", "ismc-less-effort",
          "swings-settle", "rise-time-both-controllers"]


def check(name, ok, detail=""):
    print(("ok: " if ok else "FAIL: ") + name + (" (" + detail + ")" if detail else ""))
    if not ok:
        FAILURES.append(name)


def run(cranelab, args, cwd=None, timeout=240):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    p = subprocess.run([cranelab] + args, capture_output=True, text=True, timeout=timeout,
                       cwd=cwd, env=env)
    return p.returncode, p.stdout, p.stderr


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def points(polyline):
    return [tuple(map(float, p.split(","))) for p in polyline.get("points").split()]


def value_axis(root):
    """(scene y -> value) from the y tick labels (anchored at their end, left of the plot)."""
    ticks = [(float(t.get("y")) - 4.0, float(t.text)) for t in root.iter(SVG_NS + "text")
             if t.get("text-anchor") == "end"]
    (y0, v0), (y1, v1) = ticks[0], ticks[-1]
    return lambda y: v0 + (y - y0) * (v1 - v0) / (y1 - y0)


def series_of(root):
    return {p.get("id"): p for p in root.iter(SVG_NS + "polyline") if p.get("class") == "series"}


def check_figure_files(out_dir):
    for fig in FIGURES:
        svg, png = os.path.join(out_dir, fig + ".svg"), os.path.join(out_dir, fig + ".png")
        size = png_size(png) if os.path.exists(png) else None
        check(fig + ".png is a 1600x840 PNG of some substance",
              size == (1600, 840) and os.path.getsize(png) > 20000,
              "size %s, %d bytes" % (size, os.path.getsize(png) if os.path.exists(png) else 0))
        try:
            root = ET.parse(svg).getroot()
        except (OSError, ET.ParseError) as e:
            check(fig + ".svg parses", False, str(e))
            continue
        series = series_of(root)
        for controller, label in (("ismc", "ISMC"), ("smc", "SMC")):
            line = series.get(fig + "-" + controller)
            title = line.find(SVG_NS + "title").text if line is not None else ""
            n = len(points(line)) if line is not None else 0
            check("%s.svg has the %s series with many points" % (fig, label),
                  line is not None and title.startswith(label + ", ") and n >= 500,
                  "%d points, title %r" % (n, title))
        legend = [t.text for t in root.iter(SVG_NS + "text")]
        check(fig + ".svg has a legend", "ISMC" in legend and "SMC" in legend)


def last_value(out_dir, fig, controller):
    root = ET.parse(os.path.join(out_dir, fig + ".svg")).getroot()
    return value_axis(root)(points(series_of(root)[fig + "-" + controller])[-1][1])


def peak_value(out_dir, fig, controller):
    root = ET.parse(os.path.join(out_dir, fig + ".svg")).getroot()
    to_value = value_axis(root)
    return max(abs(to_value(y)) for _, y in points(series_of(root)[fig + "-" + controller]))


def simulate_runs(a, commands, work):
    """Each run's command as the report gives it; its metrics JSON and last CSV row."""
    results = {}
    for run_id, command in commands.items():
        args = command.split()
        rc, _, err = run(a.cranelab, args[1:], cwd=work)
        check("the report's command for %s runs" % run_id, rc == 0 and args[0] == "cranelab",
              "exit %d: %s" % (rc, err.strip()))
        with open(os.path.join(work, run_id + ".json")) as f:
            metrics = json.load(f)["metrics"]
        with open(os.path.join(work, run_id + ".csv")) as f:
            last = list(csv.DictReader(f))[-1]
        results[run_id] = (metrics, last)
    return results


def close(a, b, rel=1e-9):
    if a is None or b is None:
        return a is b
    return abs(a - b) <= rel * max(1.0, abs(a), abs(b))


def same_metrics(a, b):
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same_metrics(a[k], b[k]) for k in a)
    return close(a, b)


def check_values_against_simulate(a, out_dir, data, html, work):
    runs = {r["id"]: r for r in data["runs"]}
    commands = {i: runs[i]["command"] for i in RUNS if i in runs}
    check("report.html's data has every run", sorted(commands) == sorted(RUNS))
    simulated = simulate_runs(a, commands, work)
    for run_id, (metrics, last) in simulated.items():
        check(run_id + ": the report's metrics are simulate --metrics'",
              same_metrics(runs[run_id]["metrics"], metrics))
        row = re.search(r'<tr id="run-%s">(.*?)</tr>' % re.escape(run_id), html)
        cells = re.findall(r"<td[^>]*>(.*?)</td>", row.group(1)) if row else []
        sse_mm = metrics["x"]["steady_state_error_m"] * 1e3
        shown = ("%.3f mm" if sse_mm < 1 else "%.2f mm") % sse_mm
        peak = "%.2f N" % metrics["x"]["peak_effort_N"]
        check(run_id + ": its row shows the SSE and peak F_x of simulate --metrics",
              len(cells) > 4 and cells[2] == shown and cells[4] == peak,
              "row %s, expected %s and %s" % (cells[2:5], shown, peak))
        check(run_id + ": its row shows its command",
              "<code>%s</code>" % commands[run_id] in row.group(1) if row else False)
    # The figures carry the runs' values: the end of theta and the peak of F_x.
    smc_theta_end = float(simulated["smc-eps2-stick-slip"][1]["theta"]) * 180 / 3.141592653589793
    drawn = last_value(out_dir, "theta-eps2-stick-slip", "smc")
    check("theta-eps2-stick-slip.svg ends where the SMC run does",
          abs(drawn - smc_theta_end) < 0.2, "%.3f° drawn, %.3f° simulated" % (drawn, smc_theta_end))
    peak = simulated["smc-eps0.5-coulomb"][0]["x"]["peak_effort_N"]
    drawn = peak_value(out_dir, "fx-eps0.5-coulomb", "smc")
    check("fx-eps0.5-coulomb.svg peaks where the SMC run does", abs(drawn - peak) < 0.05,
          "%.3f N drawn, %.3f N simulated" % (drawn, peak))
    wide = [simulated["smc-eps2-" + f][0]["x"]["steady_state_error_m"] * 1e3
            for f in ("coulomb", "stick-slip")]
    claim = next(c for c in data["claims"] if c["id"] == "smc-wide-layer-error")
    check("the claim smc-wide-layer-error gives simulate's SSE",
          all(("%.2f mm" % v) in claim["measured"] for v in wide), claim["measured"])


def check_html(a, out_dir, work):
    path = os.path.join(out_dir, "report.html")
    with open(path, encoding="utf-8") as f:
        html = f.read()
    check("report.html is HTML", html.startswith("<!DOCTYPE html>") and html.endswith("</html>\n"))
    external = re.findall(r'(?:src|href)\s*=|<link|<img|url\(|@import', html)
    check("report.html refers to no other file", not external, str(external[:3]))
    check("report.html inlines every figure", html.count("<svg ") == len(FIGURES) and all(
        'id="fig-%s"' % fig in html and 'id="%s-ismc"' % fig in html for fig in FIGURES))
    rc, version_out, _ = run(a.cranelab, ["--version"])
    version = version_out.split()[-1] if rc == 0 and version_out.split() else "?"
    check("report.html has the version of cranelab --version",
          '<span id="version">%s</span>' % version in html, version)
    check("report.html has the date", re.search(r"<time>\d{4}-\d\d-\d\d \d\d:\d\d:\d\d UTC</time>",
                                                html) is not None)
    for claim in CLAIMS:
        row = re.search(r'<tr id="claim-%s">(.*?)</tr>' % claim, html)
        verdict = re.findall(r'<td class="(\w+)">([^<]*)</td>$', row.group(1)) if row else []
        expected = ("reported", "does not hold") if claim == "rise-time-both-controllers" \
            else ("holds", "holds")
        check("the claims table has %s with its verdict" % claim,
              bool(verdict) and verdict[0][0] == expected[0] and
              verdict[0][1].startswith(expected[1]), str(verdict))
    for fig in FIGURES:
        caption = re.search(r'<figure id="fig-%s">.*?<figcaption>(.*?)</figcaption>' %
                            re.escape(fig), html, re.S)
        commands = re.findall(r"<code>(cranelab simulate [^<]*)</code>", caption.group(1)) \
            if caption else []
        check(fig + ": its caption gives the two commands", len(commands) == 2 and
              "--controller ismc" in commands[0] and "--controller smc" in commands[1])
    data = json.loads(re.search(r'<script type="application/json" id="report-data">\n(.*?)'
                                r'</script>', html, re.S).group(1).replace("<\\/", "</"))
    check("report.html's data has every claim and verdict",
          [c["id"] for c in data["claims"]] == CLAIMS and
          all(c["holds"] == c["asserted"] for c in data["claims"]))
    check_values_against_simulate(a, out_dir, data, html, work)


def test_report(a, work):
    out_dir = os.path.join(work, "report")
    start = time.monotonic()
    rc, out, err = run(a.cranelab, ["report", "--out", out_dir])
    wall = time.monotonic() - start
    print("cranelab report --out DIR: %.2f s wall time" % wall)
    check("report exits 0", rc == 0, "exit %d: %s" % (rc, err.strip()))
    check("report writes nothing on stderr", err == "", err.strip())
    progress = re.findall(r"^\[(\d)/8\] (\S+) ", out, re.M)
    check("a progress line per run", [p[1] for p in progress] == RUNS, str(progress))
    check("the report took under 60 s", wall < 60.0, "%.2f s" % wall)
    check("report.html was written", os.path.isfile(os.path.join(out_dir, "report.html")))
    check_figure_files(out_dir)
    check_html(a, out_dir, work)


def test_refusals(a, work):
    rc, out, err = run(a.cranelab, ["report", "--frobnicate"])
    check("an unknown option: exit 2 naming it", rc == 2 and "'--frobnicate'" in err, err.strip())
    rc, out, err = run(a.cranelab, ["report", "--out"])
    check("--out without DIR: exit 2 naming the form", rc == 2 and "--out expects a value DIR" in err,
          err.strip())
    rc, out, err = run(a.cranelab, ["report", "--tables", "a.md", "--out", "d"])
    check("--tables with --out: exit 2", rc == 2 and "--out" in err and "--tables" in err,
          err.strip())
    blocker = os.path.join(work, "a-file")
    open(blocker, "w").close()
    bad = os.path.join(blocker, "report")
    rc, out, err = run(a.cranelab, ["report", "--out", bad])
    check("an --out under a file: exit 2 before any run, naming the path and the reason",
          rc == 2 and bad in err and "Not a directory" in err and "[1/8]" not in out, err.strip())
    # report.html cannot replace a folder of that name: the last write fails.
    out_dir = os.path.join(work, "blocked")
    os.makedirs(os.path.join(out_dir, "report.html"))
    rc, out, err = run(a.cranelab, ["report", "--out", out_dir])
    target = os.path.join(out_dir, "report.html")
    check("a failed write of report.html: exit 2 naming the path and the reason",
          rc == 2 and ("cannot write '%s': not a regular file" % target) in err, err.strip())
    whole = all(png_size(os.path.join(out_dir, f + ".png")) == (1600, 840) for f in FIGURES)
    try:
        for f in FIGURES:
            ET.parse(os.path.join(out_dir, f + ".svg"))
    except (OSError, ET.ParseError):
        whole = False
    leftovers = [n for n in os.listdir(out_dir) if n.startswith(".#")]
    check("the figures written before it are whole, no temporary is left", whole and not leftovers,
          str(leftovers))


def test_tables(a, work):
    doc = os.path.join(work, "reproduction.md")
    shutil.copy(os.path.join(a.source, "docs/reproduction.md"), doc)
    rc, _, err = run(a.cranelab, ["report", "--check", doc])
    check("docs/reproduction.md is current", rc == 0, err.strip())
    with open(doc, encoding="utf-8") as f:
        text = f.read()
    with open(doc, "w", encoding="utf-8") as f:
        f.write(text.replace("| 16.18 N |", "| 16.17 N |", 1))
    rc, _, err = run(a.cranelab, ["report", "--check", doc])
    check("--check of a changed figure: exit 1 naming the fix", rc == 1 and "--tables" in err,
          err.strip())
    rc, out, err = run(a.cranelab, ["report", "--tables", doc])
    with open(doc, encoding="utf-8") as f:
        check("--tables restores the document", rc == 0 and f.read() == text, err.strip())
    plain = os.path.join(work, "plain.md")
    with open(plain, "w") as f:
        f.write("# no markers\n")
    rc, _, err = run(a.cranelab, ["report", "--check", plain])
    check("--check of a file without markers: exit 2", rc == 2 and "no generated part" in err,
          err.strip())
    rc, out, _ = run(a.cranelab, ["report", "--help"])
    check("report --help lists its options",
          rc == 0 and all(o in out for o in ("--out DIR", "--tables FILE.md", "--check FILE.md")))
    rc, out, _ = run(a.cranelab, ["--help"])
    check("cranelab --help lists report", rc == 0 and "\n  report " in out)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cranelab", required=True)
    p.add_argument("--source", required=True)
    a = p.parse_args()
    a.cranelab, a.source = os.path.abspath(a.cranelab), os.path.abspath(a.source)
    with tempfile.TemporaryDirectory() as work:
        test_report(a, work)
        test_refusals(a, work)
        test_tables(a, work)
    print("%d failure(s)" % len(FAILURES))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
