#!/usr/bin/env python3
"""Mutated bad inputs against the binary, per surface: how many crash, hang or are accepted.

usage: scripts/breakit.py BINARY [--seed N] [--per-surface N] [--timeout S]

Every input here is meant to be refused (exit 2 with one line), except the result-file
mutations of trial records, where `sweep --resume` must heal (exit 0, the record moved to
trials/rejected/). A crash is a signal or an exit code other than 0, 1 and 2; a hang is a run
past the timeout. Prints one table row per surface and the inputs that were not refused.
"""
import argparse
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
URDF = os.path.join(ROOT, "models/amos2/amos2.urdf")
STAND = os.path.join(ROOT, "scenarios/stand.yaml")
STEP = os.path.join(ROOT, "scenarios/step_13cm.yaml")
BAD_NUMBERS = ["nan", "abc", "0x10", "1e308", "-1e308", "inf", ""]


def run(args, timeout, env=None, cwd=None):
    try:
        p = subprocess.run(args, capture_output=True, text=True, timeout=timeout, env=env,
                           cwd=cwd)
        return p.returncode, p.stderr
    except subprocess.TimeoutExpired:
        return "hang", ""


def urdf_inputs(rng, n, work):
    text = open(URDF).read()
    spots = [m for m in re.finditer(r'(\w+)="([-+0-9.eE ]+)"', text)]
    out = []
    for i in range(n):
        kind = rng.random()
        if kind < 0.75:
            m = rng.choice(spots)
            parts = m.group(2).split()
            k = rng.randrange(len(parts))
            parts[k] = rng.choice(BAD_NUMBERS)
            new = text[:m.start(2)] + " ".join(parts) + text[m.end(2):]
            what = f"{m.group(1)}={' '.join(parts)!r} at byte {m.start()}"
        elif kind < 0.9:
            # a unit mix-up: every mass in grams, or every length in millimetres
            if rng.random() < 0.5:
                new = re.sub(r'<mass value="([0-9.]+)"',
                             lambda m: f'<mass value="{float(m.group(1)) * 1000:g}"', text)
                what = "masses in grams"
            else:
                new = re.sub(r'radius="([0-9.]+)"',
                             lambda m: f'radius="{float(m.group(1)) * 1000:g}"', text)
                what = "radii in millimetres"
        else:
            extra = "".join(
                f'<link name="x{j}"><inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" '
                f'ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link><joint name="xj{j}" '
                f'type="revolute"><parent link="trunk_rear"/><child link="x{j}"/><limit '
                f'lower="-1" upper="1" effort="1" velocity="1"/></joint>\n' for j in range(400))
            new = text.replace("</robot>", extra + "</robot>")
            what = "400 extra revolute joints"
        path = os.path.join(work, f"u{i}.urdf")
        open(path, "w").write(new)
        out.append((what, [STAND, "--set", f"robot.urdf={path}", "--set", "duration=0.3"], "run"))
    return out


SCENARIO_KEYS = ["duration", "world.dt", "world.gravity", "world.contact.friction",
                 "world.step_obstacle.height", "world.step_obstacle.distance", "robot.start.x",
                 "robot.start.z", "controller.rate_hz", "controller.latency_steps",
                 "controller.cpg.mi", "outcome.settle_s", "outcome.flip_deg", "scale.mass",
                 "sensors.noise", "servo.model", "world.engine"]
SCENARIO_BAD = ["1e308", "-1e308", ".nan", "abc", "[1, 2]", "{a: 1}", "''", "-1", "1e7"]


def scenario_inputs(rng, n, work):
    out = []
    bomb = "a: &a [x,x,x,x,x,x,x,x,x]\n" + "".join(
        f"{c}: &{c} [{','.join(['*' + p] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi"))
    fifo = os.path.join(work, "fifo.yaml")
    os.mkfifo(fifo)
    out.append(("alias bomb", bomb, "run"))
    out.append(("fifo", None, "fifo"))
    for i in range(n - 2):
        key = rng.choice(SCENARIO_KEYS)
        value = rng.choice(SCENARIO_BAD)
        out.append((f"{key}: {value}", f"robot: {{urdf: {URDF}}}\n" + nested(key, value), "run"))
    inputs = []
    for i, (what, text, kind) in enumerate(out):
        if kind == "fifo":
            inputs.append((what, [fifo], "run"))
            continue
        path = os.path.join(work, f"s{i}.yaml")
        open(path, "w").write(text if "robot:" in text else text + f"robot: {{urdf: {URDF}}}\n")
        inputs.append((what, [path, "--set", "duration=0.2"] if "duration" not in what
                       else [path], "run"))
    return inputs


def nested(key, value):
    parts = key.split(".")
    text = ""
    for d, p in enumerate(parts[:-1]):
        text += "  " * d + p + ":\n"
    return text + "  " * (len(parts) - 1) + f"{parts[-1]}: {value}\n"


def experiment_inputs(rng, n, work):
    base = f"scenario: {STEP}\n"
    cases = [
        ("choice of 100000", base + "trials: 1\nrandomize:\n  latency_steps: {choice: [" +
         ",".join(str(i % 21) for i in range(100000)) + "]}\n"),
        ("name ../../x", "name: ../../x\n" + base + "trials: 1\n"),
        ("name of 300 bytes", "name: " + "x" * 300 + "\n" + base + "trials: 1\n"),
        ("scenario /etc/passwd", "scenario: /etc/passwd\ntrials: 1\n"),
        ("vary list of 5000", base + "vary:\n  scale.mass: [" +
         ",".join(f"1.{i:04d}" for i in range(5000)) + "]\n"),
    ]
    bad_values = ["0", "-1", "1e308", "abc", "[]", "{}", "1.5", "100001"]
    for i in range(n - len(cases)):
        key = rng.choice(["trials", "seed", "heights", "vary", "randomize", "limit", "set"])
        v = rng.choice(bad_values)
        if key == "seed":
            v = rng.choice(["-1", "1.5", "abc", "1e308", "18446744073709551616"])
        elif key == "heights":
            v = rng.choice(["[0]", "[-0.1]", "[2]", "[.nan]", "[0.1, 0.1]", "abc"])
        elif key == "vary":
            v = rng.choice(["{scale.mass: [50]}", "{nokey: [1]}", "{scale.mass: []}",
                            "{scale.mass: {from: 1, to: 2, step: 0}}", "5"])
        elif key == "randomize":
            v = rng.choice(["{scale: {mass: {uniform: {lo: 1e308, hi: 1e308}}}}",
                            "{keys: {robot.start.x: {uniform: {lo: -1e308, hi: 1e308}}}}",
                            "{start_distance_m: -1}", "{latency_steps: {choice: [99]}}"])
        elif key == "limit":
            v = rng.choice(["{lo_m: 0.2, hi_m: 0.1}", "{batch: 1}", "{max_trials: 1e9}"])
        elif key == "set":
            v = rng.choice(["[duration=abc]", "[nokey=1]", "[world.dt=1]", "5"])
        cases.append((f"{key}: {v}", base + ("" if key == "trials" else "trials: 1\n") +
                      f"{key}: {v}\n"))
    inputs = []
    for i, (what, text) in enumerate(cases):
        path = os.path.join(work, f"e{i}.yaml")
        open(path, "w").write(text)
        inputs.append((what, [path, "--count"], "sweep"))
    return inputs


def cli_inputs(rng, n, work):
    options = [
        ("run", [STAND, "--seed", "-1"]), ("run", [STAND, "--seed", "1e23"]),
        ("run", [STEP, "--height", "1e308"]), ("run", [STEP, "--height", "nan"]),
        ("run", [STAND, "--max-wall", "-1"]), ("run", [STAND, "--trace", "/dev/null"]),
        ("run", [STAND, "--set", "duration="]), ("run", [STAND, "--set", "duration"]),
        ("sweep", [os.path.join(ROOT, "experiments/ci_sweep.yaml"), "--shard", "5/2"]),
        ("sweep", [os.path.join(ROOT, "experiments/ci_sweep.yaml"), "--jobs", "-1"]),
        ("render", [STAND, "--fps", "1e-9", "--out", os.path.join(work, "frames")]),
        ("render", [STAND, "--duration", "1e-9", "--out", os.path.join(work, "frames")]),
        ("render", [STAND, "--video=-y.mp4"]), ("render", [STAND, "--video", "pipe:1"]),
        ("render", [STAND, "--video", "file:x.mp4"]),
        ("compare", [os.path.join(ROOT, "tests/data/summary_ok.json")] * 2 +
         ["--fail-if-worse", "2"]),
        ("limit", [os.path.join(ROOT, "experiments/ci_sweep.yaml"), "--target", "1.5"]),
    ]
    out = []
    for i in range(n):
        cmd, args = options[i % len(options)]
        out.append((f"{cmd} {' '.join(args)}", args, cmd))
    return out


def result_inputs(rng, n, work, binary, timeout):
    # one real sweep, then its records and summary mutated
    exp = os.path.join(work, "small.yaml")
    open(exp, "w").write(f"name: small\nscenario: {STEP}\nheights: [0.09]\ntrials: 2\n"
                         "set: [\"duration=1\"]\n")
    good = os.path.join(work, "good")
    subprocess.run([binary, "sweep", exp, "--out", good, "--quiet"], capture_output=True)
    summary = json.load(open(os.path.join(good, "summary.json")))
    out = []
    for i in range(n):
        if i % 2 == 0:
            d = os.path.join(work, f"r{i}")
            shutil.copytree(good, d)
            rec = os.path.join(d, "trials", "h0.090_t000.json")
            text = open(rec).read()
            choice = rng.randrange(5)
            if choice == 0:
                text = text[:rng.randrange(len(text))]
                what = "truncated record"
            elif choice == 1:
                text = text.replace('"outcome": "timeout"', '"outcome": "climbed"')
                what = "outcome edited to climbed"
            elif choice == 2:
                text = open(os.path.join(d, "trials", "h0.090_t001.json")).read()
                what = "another trial's record"
            elif choice == 3:
                text = text.replace('"seed": ', '"seed": 9')
                what = "seed edited"
            else:
                text = "\x00garbage" * rng.randrange(1, 100)
                what = "garbage"
            open(rec, "w").write(text)
            out.append((what, [exp, "--out", d, "--quiet", "--resume"], "resume"))
        else:
            s = json.loads(json.dumps(summary))
            c = s["cells"][0]
            field = rng.choice(["trials", "successes", "rate", "outcomes", "wilson95"])
            c[field] = rng.choice({"trials": [0, -1, 2147483647, 5],
                                   "successes": [5, -1, 2147483647],
                                   "rate": [0.5, 2, -1], "outcomes": [{}, {"climbed": 99}],
                                   "wilson95": [[2, 3], [-1, 0]]}[field])
            path = os.path.join(work, f"summary{i}.json")
            json.dump(s, open(path, "w"))
            out.append((f"summary {field}={c[field]}",
                        [path, os.path.join(good, "summary.json")], "compare"))
    return out


def environment_inputs(work):
    exp = os.path.join(work, "small.yaml")
    cases = [
        ("TMPDIR missing", {"TMPDIR": "/nonexistent"}, "ok"),
        ("TMPDIR a file", {"TMPDIR": exp}, "ok"),
        ("PATH without python", {"PATH": "/nonexistent"}, "ok"),
        ("SLURM_ARRAY_TASK_ID=abc", {"SLURM_ARRAY_TASK_ID": "abc"}, "refused"),
        ("SLURM_ARRAY_TASK_ID=5 COUNT=2",
         {"SLURM_ARRAY_TASK_ID": "5", "SLURM_ARRAY_TASK_COUNT": "2"}, "refused"),
        ("SLURM id without count", {"SLURM_ARRAY_TASK_ID": "1"}, "refused"),
        ("JOB_COMPLETION_INDEX without --shard-count", {"JOB_COMPLETION_INDEX": "0"}, "refused"),
        ("AWS index 1e99", {"AWS_BATCH_JOB_ARRAY_INDEX": "1e99"}, "refused"),
        ("AMOSCLIMB_SCRIPTS_DIR missing", {"AMOSCLIMB_SCRIPTS_DIR": "/nonexistent"}, "ok"),
    ]
    return cases


def classify(code, expect_ok=False):
    if code == "hang":
        return "hang"
    if not isinstance(code, int) or code < 0 or code > 2:
        return "crash"
    if expect_ok:
        return "ok" if code == 0 else "refused"
    return "accepted" if code == 0 else "refused"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--seed", type=int, default=27)
    ap.add_argument("--per-surface", type=int, default=60)
    ap.add_argument("--timeout", type=float, default=20)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    work = tempfile.mkdtemp(prefix="amosclimb_breakit_")
    rows = []
    surfaces = [("URDF", urdf_inputs(rng, a.per_surface, work)),
                ("scenario YAML", scenario_inputs(rng, a.per_surface, work)),
                ("experiment YAML", experiment_inputs(rng, a.per_surface, work)),
                ("CLI", cli_inputs(rng, a.per_surface, work)),
                ("result files", result_inputs(rng, a.per_surface, work, a.binary, a.timeout))]
    for name, inputs in surfaces:
        counts = {"crash": 0, "hang": 0, "accepted": 0, "refused": 0, "ok": 0}
        notes = []
        for what, args, cmd in inputs:
            sub = {"resume": "sweep"}.get(cmd, cmd)
            code, err = run([a.binary, sub] + args, a.timeout)
            # a resumed sweep must heal: exit 0 with the record moved aside
            if cmd == "resume":
                moved = os.path.isdir(os.path.join(args[2], "trials", "rejected"))
                c = "ok" if code == 0 and moved else ("refused" if code == 2 else classify(code))
                if code == 0 and not moved:
                    c = "accepted"
            else:
                c = classify(code)
                if c == "refused" and err.count("\n") != 1:
                    notes.append(f"  {name}: {what}: {err.count(chr(10))} error lines")
            counts[c] += 1
            if c in ("crash", "hang", "accepted"):
                notes.append(f"  {name}: {c}: {what} ({err.strip()[:120]})")
        rows.append((name, len(inputs), counts, notes))
    env_counts = {"crash": 0, "hang": 0, "accepted": 0, "refused": 0, "ok": 0}
    env_notes = []
    exp = os.path.join(work, "small.yaml")
    for what, extra, expect in environment_inputs(work):
        env = dict(os.environ, **extra)
        out = os.path.join(work, "env_" + re.sub(r"\W", "_", what))
        code, err = run([a.binary, "sweep", exp, "--out", out, "--quiet"], a.timeout, env=env)
        c = classify(code, expect_ok=(expect == "ok"))
        if expect == "ok" and c != "ok":
            env_notes.append(f"  environment: {what}: exit {code} ({err.strip()[:120]})")
            c = "accepted" if c == "refused" else c
        elif expect == "refused" and c == "accepted":
            env_notes.append(f"  environment: accepted: {what}")
        env_counts[c] += 1
    rows.append(("environment", len(environment_inputs(work)), env_counts, env_notes))
    print("| surface | inputs | crashes | hangs | bad input accepted (exit 0) | refused "
          "(exit 2) | healed/ok |")
    print("|---|---|---|---|---|---|---|")
    for name, n, c, _ in rows:
        print(f"| {name} | {n} | {c['crash']} | {c['hang']} | {c['accepted']} | {c['refused']} "
              f"| {c['ok']} |")
    for _, _, _, notes in rows:
        for line in notes:
            print(line)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
