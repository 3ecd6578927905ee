"""Checks that a run continued from a checkpoint is bit for bit the run that
was never stopped: every result file (VTU, VTP, PVD, history.csv) equal byte
for byte, and the log's step lines after the checkpoint equal (step number,
t, dt, Newton iterations, conservation; wall times and ETA left out).
MODE "end": the first run ends at END_FIRST and writes a checkpoint there
(END_FIRST must be an output time of a case with output.interval > 0, so
that both runs land on it); MODE "signal": the first run gets SIGTERM after step 5
and must exit 143 with a checkpoint.
usage: check_restart.py MMALE CASE WORK_DIR MODE [END_FIRST]"""
import filecmp
import os
import re
import shutil
import signal
import subprocess
import sys

CHECKPOINT_INTERVAL = 25


def write_case(source, path, end=None):
    with open(source) as f:
        text = f.read()
    text, n = re.subn(r"^\[output\]$", f"[output]\ncheckpoint_interval = {CHECKPOINT_INTERVAL}", text, flags=re.M)
    assert n == 1, "the case needs an [output] section"
    if end is not None:
        text, n = re.subn(r"^end = .*$", f"end = {end}", text, count=1, flags=re.M)
        assert n == 1, "the case needs time.end"
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def run(command, expected=0):
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
    assert result.returncode == expected, f"{' '.join(command)}: exit {result.returncode}:\n{result.stdout[-2000:]}"
    return result.stdout


def interrupted_run(mmale, case, out):
    process = subprocess.Popen([mmale, case, "--output", out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True)
    for line in process.stdout:
        if line.startswith("step 5 "):
            process.send_signal(signal.SIGTERM)
            break
    rest = process.communicate(timeout=600)[0]
    assert process.returncode == 128 + signal.SIGTERM, f"exit {process.returncode}, expected 143:\n{rest[-2000:]}"


def step_lines(log_path, after_step):
    """The log's step and finish lines after step `after_step`, without the
    elapsed-time prefix and the ETA."""
    lines, step = [], 0
    with open(log_path) as f:
        for line in f:
            line = re.sub(r"^\[[^]]*\] ", "", line.rstrip("\n"))
            match = re.match(r"step (\d+) ", line)
            if match:
                step = int(match.group(1))
            if step <= after_step:
                continue
            if match:
                lines.append(re.sub(r"  ETA .*$", "", line))
            elif line.startswith("finished:") or line.startswith("  remap:"):
                lines.append(line)
    return lines


def checkpoint_step(log_path):
    with open(log_path) as f:
        steps = re.findall(r"restarted from .* after step (\d+)", f.read())
    assert len(steps) == 1, "the restarted log does not say where it restarted"
    return int(steps[0])


def refused(command, message):
    output = run(command, expected=1)
    assert message in output, f"expected '{message}' in:\n{output}"


def refusals(mmale, source, work, case, full):
    """A restart refuses, with exit 1 and the reason, a checkpoint at the
    case's end, one of a case with another material, and a damaged one."""
    final = os.path.join(full, "case.checkpoint")
    out = os.path.join(work, "refused")
    refused([mmale, case, "--quiet", "--output", out, "--restart", final], "nothing to continue")
    other = os.path.join(work, "other", "case.toml")
    write_case(source, other)
    with open(other) as f:
        text = f.read()
    text, n = re.subn(r"^density = ([0-9.e+]+)$", lambda m: f"density = {1.5 * float(m.group(1))}", text, count=1,
                      flags=re.M)
    assert n == 1, "the case needs a material density"
    with open(other, "w") as f:
        f.write(text)
    refused([mmale, other, "--quiet", "--output", out, "--restart", final], "a material's density or parameters differ")
    damaged = os.path.join(work, "damaged.checkpoint")
    with open(final, "rb") as f:
        data = f.read()
    with open(damaged, "wb") as f:
        f.write(data[:-1])
    refused([mmale, case, "--quiet", "--output", out, "--restart", damaged], "corrupt or truncated")


def main():
    mmale, source, work, mode = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    case = os.path.join(work, "case.toml")
    write_case(source, case)
    full, continued = os.path.join(work, "full"), os.path.join(work, "continued")
    run([mmale, case, "--quiet", "--output", full])
    if mode == "end":
        first = os.path.join(work, "first", "case.toml")  # same stem, so the same file names
        write_case(source, first, end=sys.argv[5])
        run([mmale, first, "--quiet", "--output", continued])
    else:
        interrupted_run(mmale, case, continued)
    checkpoint = os.path.join(continued, "case.checkpoint")
    assert os.path.exists(checkpoint), "no checkpoint was written"
    run([mmale, case, "--quiet", "--output", continued, "--restart", checkpoint])

    ignored = {"mmale.log", "case.checkpoint", ".mmale.lock"}
    names = sorted(set(os.listdir(full)) - ignored)
    extra = sorted(set(os.listdir(continued)) - ignored - set(names))
    assert not extra, f"the continued run left files the full run does not have: {extra}"
    differing = [n for n in names if not filecmp.cmp(os.path.join(full, n), os.path.join(continued, n), shallow=False)]
    assert not differing, f"files differ from the uninterrupted run: {differing}"
    step = checkpoint_step(os.path.join(continued, "mmale.log"))
    expected = step_lines(os.path.join(full, "mmale.log"), step)
    got = step_lines(os.path.join(continued, "mmale.log"), step)
    assert got == expected, "log lines differ:\n" + "\n".join(
        f"- {a}\n+ {b}" for a, b in zip(expected, got) if a != b)[:3000]
    assert len(expected) > 5, "the restart continued for too few steps to show anything"
    refusals(mmale, source, work, case, full)
    print(f"{mode}: restarted after step {step}; {len(names)} result files and {len(expected)} log lines "
          "equal to the uninterrupted run's")


if __name__ == "__main__":
    main()
