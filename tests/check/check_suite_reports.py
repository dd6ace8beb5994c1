"""gwdebug check with a 3-case suite and one deliberate mismatch: exit 3; the JUnit XML has the
elements its schema requires (testsuites > testsuite with tests/failures/errors/time > testcase
with name/classname/time, and one <failure> with a message in the mismatching case only); the HTML
report names the failing case and embeds its difference image (the PNG written to --out, byte for
byte). Then: a missing golden is written out to --out and fails; --update writes it and lists what
changed; the suite's own errors are one line naming the file and the field.

  /usr/bin/python3 check_suite_reports.py GWDEBUG OUT_DIR BUILTIN SMALL_MODEL GOLDEN_DIR
"""

import base64
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

PANELS = "timeline,scene,parameters,inspector,attention,importance,world_state,metrics,compare," \
         "failures,bookmarks"
failures = []


def check(what, ok, detail=""):
    if ok:
        print(f"ok: {what}")
    else:
        failures.append(f"{what}: {detail}")


def main():
    gwdebug, out, builtin, model, goldens = sys.argv[1:6]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    mine = os.path.join(out, "goldens")
    os.makedirs(mine)
    for name in ("highway_merge", "urban_stop_and_go", "k_1"):
        shutil.copy(os.path.join(goldens, name + ".png"), mine)
    suite = {
        "suite": "three cases",
        "defaults": {"options": ["--model", model, "--frame", "20", "--panels", PANELS]},
        "cases": [
            {"name": "merge", "scene": f"{builtin}/highway_merge.gwscene.json",
             "golden": "goldens/highway_merge.png"},
            {"name": "k_1", "about": "K = 1 must show", "scene":
             f"{builtin}/urban_stop_and_go.gwscene.json", "options": ["--k", "1"],
             "golden": "goldens/k_1.png", "differs_from": "urban"},
            {"name": "urban", "scene": f"{builtin}/urban_stop_and_go.gwscene.json",
             "options": ["--k", "2"], "golden": "goldens/urban_stop_and_go.png",
             "threshold": 0.001},
        ],
    }
    path = os.path.join(out, "suite.json")
    with open(path, "w") as f:
        json.dump(suite, f, indent=1)
    junit, html, cand = (os.path.join(out, n) for n in ("report.xml", "report.html", "cand"))
    r = subprocess.run([gwdebug, "check", path, "--junit", junit, "--html", html, "--out", cand],
                       capture_output=True, text=True)
    print(r.stdout + r.stderr, end="")
    check("a mismatch exits 3", r.returncode == 3, f"exit {r.returncode}")
    check("the summary counts", "three cases: 3 of 4 checks passed, 1 failed, 0 could not run"
          in r.stdout, r.stdout)

    root = ET.parse(junit).getroot()
    check("JUnit root is <testsuites>", root.tag == "testsuites", root.tag)
    suites = root.findall("testsuite")
    check("one <testsuite>", len(suites) == 1, str(len(suites)))
    ts = suites[0]
    for attr, want in (("name", "three cases"), ("tests", "4"), ("failures", "1"), ("errors", "0")):
        check(f"testsuite {attr}={want}", ts.get(attr) == want, str(ts.get(attr)))
    check("testsuite time", re.fullmatch(r"\d+\.\d+", ts.get("time") or "") is not None,
          str(ts.get("time")))
    cases = ts.findall("testcase")
    names = [c.get("name") for c in cases]
    check("a <testcase> per check", names == ["merge", "k_1", "k_1 differs from urban", "urban"],
          str(names))
    for c in cases:
        check(f"testcase {c.get('name')} has classname and time",
              c.get("classname") == "three cases" and c.get("time") is not None, str(c.attrib))
    failed = [c for c in cases if c.find("failure") is not None]
    check("only 'urban' has a <failure>", [c.get("name") for c in failed] == ["urban"],
          str([c.get("name") for c in failed]))
    if failed:
        message = failed[0].find("failure").get("message") or ""
        check("the failure's message", "does not match" in message, message)

    with open(html) as f:
        page = f.read()
    check("the HTML names the failing case", "FAILED: urban" in page, "no 'FAILED: urban'")
    with open(os.path.join(cand, "differences", "urban.png"), "rb") as f:
        diff = base64.b64encode(f.read()).decode()
    section = page[page.find('id="urban"'):]
    check("the HTML embeds the difference image",
          f'<figure class="difference"><img alt="difference" title="{cand}/differences/urban.png" '
          f'src="data:image/png;base64,{diff}"' in section, "not the diff PNG's bytes")
    check("the passed cases are listed", "<li>merge: matches" in page, "")

    # A missing golden is written out (to --out) and fails; --update writes it, then it passes.
    os.remove(os.path.join(mine, "highway_merge.png"))
    r = subprocess.run([gwdebug, "check", path, "--case", "merge", "--out", cand],
                       capture_output=True, text=True)
    check("a missing golden fails", r.returncode == 3 and "no golden" in r.stderr and
          f"the candidate is {cand}/merge.png" in r.stderr, r.stderr)
    r = subprocess.run([gwdebug, "check", path, "--update", "--out", cand],
                       capture_output=True, text=True)
    check("--update writes the missing golden and the changed one",
          r.returncode == 0 and "ok merge: new golden" in r.stdout and
          "ok urban: updated" in r.stdout and "ok k_1: unchanged" in r.stdout, r.stdout + r.stderr)
    r = subprocess.run([gwdebug, "check", path, "--out", cand], capture_output=True, text=True)
    check("after --update all pass", r.returncode == 0, r.stdout + r.stderr)

    def suite_error(what, edit, code, text):
        bad = json.loads(json.dumps(suite))
        edit(bad)
        p = os.path.join(out, "bad.json")
        with open(p, "w") as f:
            json.dump(bad, f)
        r = subprocess.run([gwdebug, "check", p, "--out", cand], capture_output=True, text=True)
        lines = r.stderr.strip().splitlines()
        check(what, r.returncode == code and len(lines) == 1 and text in lines[0],
              f"exit {r.returncode}: {r.stderr.strip()}")

    suite_error("an unknown key", lambda s: s["cases"][1].update(golen="x.png"), 1,
                f"{out}/bad.json: cases[1].golen: unknown key")
    suite_error("an unknown variable", lambda s: s["cases"][0].update(scene="${NOPE}/a.json"), 1,
                "cases[0].scene: unknown variable ${NOPE} (give it with --var NOPE=VALUE)")
    suite_error("a threshold out of range", lambda s: s["cases"][2].update(threshold=2), 1,
                "cases[2].threshold: expected a fraction of pixels in [0, 1]")
    suite_error("differs_from no case", lambda s: s["cases"][1].update(differs_from="nope"), 1,
                "cases[1].differs_from: 'nope' is no other case of this suite")
    suite_error("two cases of one name", lambda s: s["cases"][2].update(name="merge"), 1,
                "cases[2].name: 'merge' names two cases")
    # A differs_from proof that fails: the options changed nothing visible.
    same = json.loads(json.dumps(suite))
    same["cases"].append({"name": "merge_again", "scene": f"{builtin}/highway_merge.gwscene.json",
                          "golden": "goldens/highway_merge.png", "differs_from": "merge"})
    p = os.path.join(out, "same.json")
    with open(p, "w") as f:
        json.dump(same, f)
    r = subprocess.run([gwdebug, "check", p, "--case", "merge_again", "--out", cand],
                       capture_output=True, text=True)
    check("a differs_from proof fails when the pictures are equal", r.returncode == 3 and
          "FAILED merge_again differs from merge: the picture matches" in r.stderr and
          "its options changed nothing visible" in r.stderr, r.stdout + r.stderr)
    # No case's candidate is another's difference image: "urban.diff" beside the failing "urban".
    clash = json.loads(json.dumps(suite))
    clash["cases"].append({"name": "urban.diff", "scene": f"{builtin}/highway_merge.gwscene.json",
                           "golden": "goldens/highway_merge.png"})
    p = os.path.join(out, "clash.json")
    with open(p, "w") as f:
        json.dump(clash, f)
    with open(os.path.join(mine, "urban_stop_and_go.png"), "rb") as f:
        urban_golden = f.read()
    shutil.copy(os.path.join(goldens, "k_1.png"), os.path.join(mine, "urban_stop_and_go.png"))
    r = subprocess.run([gwdebug, "check", p, "--case", "urban", "--case", "urban.diff", "--out",
                        cand], capture_output=True, text=True)
    with open(os.path.join(cand, "urban.diff.png"), "rb") as f, \
            open(os.path.join(mine, "highway_merge.png"), "rb") as g:
        check("a case named like another's difference image keeps its candidate",
              r.returncode == 3 and "ok urban.diff: matches" in r.stdout and f.read() == g.read() and
              os.path.exists(os.path.join(cand, "differences", "urban.png")), r.stdout + r.stderr)
    with open(os.path.join(mine, "urban_stop_and_go.png"), "wb") as f:
        f.write(urban_golden)
    # --out where the goldens are would overwrite a golden that does not match: refused.
    for where in (mine, out):
        r = subprocess.run([gwdebug, "check", path, "--out", where], capture_output=True, text=True)
        check(f"--out {where} holding goldens is refused", r.returncode == 2 and
              "holds the golden" in r.stderr and len(r.stderr.strip().splitlines()) <= 2, r.stderr)
    # A case whose options are wrong cannot run: an error, reported as such (exit 1).
    bad = json.loads(json.dumps(suite))
    bad["cases"][0]["options"] = ["--bogus"]
    p = os.path.join(out, "bad.json")
    with open(p, "w") as f:
        json.dump(bad, f)
    r = subprocess.run([gwdebug, "check", p, "--out", cand, "--junit", junit], capture_output=True,
                       text=True)
    check("a case with a bad option is an error", r.returncode == 1 and
          "ERROR merge: options: The following argument was not expected: --bogus" in r.stderr,
          r.stderr)
    check("... and a JUnit <error>",
          ET.parse(junit).getroot().find("testsuite").get("errors") == "1", "")
    if failures:
        sys.exit("error: " + "\n".join(failures))


if __name__ == "__main__":
    main()
