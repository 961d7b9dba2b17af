"""One name per thing (issue 26 item 2): every front end's names against the table
"Names" of docs/json.md, parsed from the doc so that it cannot drift.

The front ends: the CLI (JSON and CSV of matrices, frf, tf, ride, export --format csv and
json), this Python package, the Octave export (run in GNU Octave), the Python export
(imported) and the FMU's modelDescription.xml; on a shipped model and on a model with named
inputs (which the exports refuse, as the table says).

The CLI is run from the repository (cargo run --release), or as $SEATDYN_BIN when set.
"""

import csv
import io
import json
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import pytest

import seatdyn

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = "case3-21"
NAMED = "model-spec/examples/half-car-seat.yaml"
# docs/spec.md's site tags and ISO 2631-1's measuring locations.
SITES = ["seat_pan", "backrest", "feet", "head", "floor"]
LOCATIONS = ["seat", "backrest", "feet"]
FRONT_ENDS = ["CLI JSON and flags", "CLI CSV", "Python package", "Octave export",
              "Python export", "FMU"]


def run(*args, ok=True):
    exe = os.environ.get("SEATDYN_BIN")
    cmd = [exe] if exe else ["cargo", "run", "--quiet", "--release", "-p", "seatdyn-cli", "--"]
    out = subprocess.run(cmd + list(args), cwd=ROOT, capture_output=True, text=True)
    assert (out.returncode == 0) == ok, out.stderr
    return out


def cli_json(*args):
    return json.loads(run(*args).stdout)


def table():
    """{thing: {front end: [pattern, ...]}} from docs/json.md's "Names" table."""
    text = (ROOT / "docs" / "json.md").read_text()
    section = text.split("\n## Names\n", 1)[1].split("\n## ", 1)[0]
    rows = [l for l in section.splitlines() if l.startswith("|")]
    head = [c.strip() for c in rows[0].strip("|").split("|")]
    assert head == ["thing"] + FRONT_ENDS, head
    out = {}
    for line in rows[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        out[cells[0]] = {
            fe: re.findall(r"`([^`]+)`", cell) for fe, cell in zip(head[1:], cells[1:])
        }
    return out


class Vocabulary:
    """What the placeholders of the table stand for in one model."""

    def __init__(self, dofs, inputs, params):
        self.dofs, self.inputs, self.params = dofs, inputs, params

    def regex(self, pattern):
        alt = lambda names: "(?:" + "|".join(re.escape(n) for n in names) + ")"
        states = self.dofs + [d + "_v" for d in self.dofs]
        parts = {
            "<dof>": alt(self.dofs),
            "<input>": alt(self.inputs),
            "<param>": alt(self.params) if self.params else "(?!)",
            "<site>": alt(SITES),
            "<axis>": "[xz]",
            "<location>": alt(LOCATIONS),
            "<state>": alt(states),
            "<unit>": "[a-z0-9]+(?:_[a-z0-9]+)*",
            "<quantity>": "[a-z0-9_]+",
        }
        out, i = "", 0
        while i < len(pattern):
            m = re.match(r"<[a-z]+>", pattern[i:])
            if m:
                out += parts[m.group(0)]
                i += len(m.group(0))
            elif pattern[i] == "[":
                out += "(?:"
                i += 1
            elif pattern[i] == "]":
                out += ")?"
                i += 1
            else:
                out += re.escape(pattern[i])
                i += 1
        return re.compile(out)


def check(names, thing, front_end, vocab, spelled=None, complete=None):
    """Every name in `names` is spelled as the table says `thing` is in `front_end`; with
    `complete`, every name of that list appears."""
    patterns = table()[thing][front_end]
    assert patterns, f"the table has no {thing} for {front_end}, yet it writes {names[:3]}"
    names = list(names)
    assert names, f"{front_end}: no {thing} names to check"
    for n in names:
        assert any(vocab.regex(p).fullmatch(n) for p in patterns), (
            f"{front_end}: {thing} `{n}` is not spelled {patterns}")
    if complete is not None:
        missing = set(complete) - set(names)
        assert not missing, f"{front_end}: {thing} names missing: {sorted(missing)}"


def vocabulary(model):
    m = cli_json("matrices", model, "--json")
    cols = m["inputs"]
    inputs = cols[: len(cols) // 2]
    params = list(seatdyn.load(model).params_default)
    return m, Vocabulary(m["dof"], inputs, params)


def cli_fronts(model, vocab, m):
    fe = "CLI JSON and flags"
    dofs, inputs = vocab.dofs, vocab.inputs
    check(m["dof"], "DOF", fe, vocab, complete=dofs)
    check(m["inputs"][: len(inputs)], "input", fe, vocab, complete=inputs)
    check(m["inputs"][len(inputs):], "input derivative", fe, vocab,
          complete=[i + "_dot" for i in inputs])
    ss = m["state_space"]
    check(ss["inputs"], "input", fe, vocab, complete=inputs)
    check(ss["states"][: len(dofs)], "DOF", fe, vocab, complete=dofs)
    check(ss["states"][len(dofs):], "velocity state", fe, vocab)
    f = cli_json("frf", model, "--input", inputs[-1], "--freq", "1:3:1", "--json")
    check([f["input"]], "input", fe, vocab)
    check(list(f["response"]), "DOF", fe, vocab, complete=dofs)
    t = cli_json("tf", model, "--input", inputs[-1], "--output", "seat_pan.z", "--json")
    check([t["output"]], "site channel", fe, vocab)
    check([t["input"]], "input", fe, vocab)
    r = cli_json("ride", model, "--excitation", "road:C:60", "--duration-s", "20", "--json")
    check(list(r["a_w_m_s2"]), "ISO 2631-1 channel", fe, vocab)

    fe = "CLI CSV"
    head = run("frf", model, "--input", inputs[-1], "--freq", "1:3:1",
               "--csv").stdout.splitlines()[0].split(",")
    assert head[0] == "freq_hz"
    check(head[1:], "DOF", fe, vocab)
    history = ROOT / "target" / f"names-history-{os.getpid()}.csv"
    rows = list(csv.reader(io.StringIO(run("ride", model, "--excitation", "road:C:60",
                                           "--duration-s", "20", "--csv",
                                           "--history", str(history)).stdout)))
    channels = [q for q, *_ in rows[1:] if q.startswith("a_w_m_s2.")]
    check(channels, "ISO 2631-1 channel", fe, vocab)
    # ride --history: time, the floor, then each channel's acceleration (`seat.z_m_s2`).
    head = history.read_text().splitlines()[0].split(",")
    history.unlink()
    assert head[:3] == ["time_s", "x0_m", "z0_m"], head
    check(head[3:], "ISO 2631-1 channel", fe, vocab, complete=[c + "_m_s2" for c in r["a_w_m_s2"]])


def python_package(model, vocab):
    fe = "Python package"
    m = seatdyn.load(model)
    check(m.dof_names, "DOF", fe, vocab, complete=vocab.dofs)
    n = len(vocab.inputs)
    check(m.inputs[:n], "input", fe, vocab, complete=vocab.inputs)
    check(m.inputs[n:], "input derivative", fe, vocab,
          complete=[i + "_dot" for i in vocab.inputs])
    check(list(m.params_default), "parameter", fe, vocab, complete=vocab.params)
    # A site channel is taken by the same spelling as on the command line.
    m.tf(vocab.inputs[-1], "seat_pan.z")
    r = m.ride(excitation="road:C:60", duration_s=20.0)
    check(list(r["a_w_m_s2"]), "ISO 2631-1 channel", fe, vocab)


def exports(model, vocab, tmp):
    e = json.loads(run("export", model, "--format", "json", "--out", "-").stdout)
    fe = "CLI JSON and flags"
    n = len(vocab.dofs)
    check(e["dof"], "DOF", fe, vocab, complete=vocab.dofs)
    check(e["inputs"], "input", fe, vocab, complete=vocab.inputs)
    check(e["f_c_columns"][:2], "input", fe, vocab, complete=vocab.inputs)
    check(e["f_c_columns"][2:], "input derivative", fe, vocab)
    check(e["states"][n:], "velocity state", fe, vocab)
    check(e["outputs"][n:], "site channel", fe, vocab)
    check([p["name"] for p in e["params"]], "parameter", fe, vocab, complete=vocab.params)
    sites = e["outputs"][n:]

    fe = "CLI CSV"
    rows = list(csv.DictReader(io.StringIO(run("export", model, "--format", "csv", "--out",
                                               "-").stdout)))
    by = lambda mat, key: list(dict.fromkeys(r[key] for r in rows if r["matrix"] == mat))
    check(by("f_c", "col_name")[:2], "input", fe, vocab, complete=vocab.inputs)
    check(by("f_c", "col_name")[2:], "input derivative", fe, vocab)
    check(by("state_space.A", "row_name")[n:], "velocity state", fe, vocab)
    check(by("state_space.C", "row_name")[n:], "site channel", fe, vocab, complete=sites)
    check(by("M", "row_name"), "DOF", fe, vocab, complete=vocab.dofs)

    fe = "Python export"
    run("export", model, "--format", "python", "--out", str(tmp / "mod.py"))
    sys.path.insert(0, str(tmp))
    try:
        import mod
    finally:
        sys.path.remove(str(tmp))
    check(mod.DOF_NAMES, "DOF", fe, vocab, complete=vocab.dofs)
    check(mod.STATE_NAMES[n:], "velocity state", fe, vocab)
    check(mod.INPUT_NAMES, "input", fe, vocab, complete=vocab.inputs)
    check(mod.OUTPUT_NAMES[n:], "site channel", fe, vocab, complete=sites)
    check(list(mod.PARAMS), "parameter", fe, vocab, complete=vocab.params)

    fe = "Octave export"
    octave = tmp / "octave"
    run("export", model, "--format", "matlab", "--out", str(octave))
    stem = e["model"].replace("-", "_")
    script = (f"[A, B, C, D, names] = {stem}_state_space(struct());"
              "printf('S %s\\n', names.StateName{:}); printf('I %s\\n', names.InputName{:});"
              "printf('O %s\\n', names.OutputName{:});"
              f"printf('P %s\\n', fieldnames({stem}_params()){{:}});")
    out = subprocess.run(["octave", "--no-gui", "--quiet", "--eval", script], cwd=octave,
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    got = {}
    for line in out.stdout.splitlines():
        if line[:2] in ("S ", "I ", "O ", "P "):
            got.setdefault(line[0], []).append(line[2:])
    check(got["S"][:n], "DOF", fe, vocab, complete=vocab.dofs)
    check(got["S"][n:], "velocity state", fe, vocab)
    check(got["I"], "input", fe, vocab, complete=vocab.inputs)
    check(got["O"][n:], "site channel", fe, vocab, complete=sites)
    check(got["P"], "parameter", fe, vocab, complete=vocab.params)

    fe = "FMU"
    fmu = tmp / "m.fmu"
    run("export", model, "--format", "fmu", "--out", str(fmu))
    xml = ElementTree.fromstring(zipfile.ZipFile(fmu).read("modelDescription.xml"))
    assert xml.get("variableNamingConvention") == "structured"
    var = [(v.get("name"), v.get("causality")) for v in xml.iter("ScalarVariable")]
    pick = lambda c: [n for n, k in var if k == c]
    check(pick("input"), "input", fe, vocab, complete=vocab.inputs)
    check(pick("parameter"), "parameter", fe, vocab, complete=vocab.params)
    outputs = pick("output")
    check(outputs[:n], "DOF", fe, vocab, complete=vocab.dofs)
    check(outputs[n:], "site channel", fe, vocab, complete=sites)
    local = pick("local")
    check([l for l in local if not l.startswith("der(")], "velocity state", fe, vocab)
    check([l for l in local if l.startswith("der(")], "state derivative", fe, vocab)


@pytest.mark.parametrize("model", [SHIPPED, NAMED])
def test_every_front_end_spells_every_name_as_the_table(model, tmp_path):
    m, vocab = vocabulary(model)
    if model == NAMED:
        assert vocab.inputs == ["z_front", "z_rear"], vocab.inputs
    else:
        assert vocab.inputs == ["x0", "z0"], vocab.inputs
    cli_fronts(model, vocab, m)
    python_package(model, vocab)
    if model == NAMED:
        # The table's export columns hold for the default floor inputs only.
        out = run("export", model, "--format", "json", "--out", "-", ok=False)
        assert "declares named inputs" in out.stderr
    else:
        exports(model, vocab, tmp_path)


def test_table_covers_the_renamed_spellings():
    t = table()
    assert t["input derivative"]["CLI JSON and flags"] == ["<input>_dot"]
    assert t["site channel"]["FMU"] == ["<site>.<axis>"]
    v = Vocabulary(["z1"], ["x0", "z0"], [])
    for old in ["xd0", "zd0", "z0_rate"]:
        assert not v.regex("<input>_dot").fullmatch(old)
    assert not v.regex("<site>.<axis>").fullmatch("seat_pan_z")
