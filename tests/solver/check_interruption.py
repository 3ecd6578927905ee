"""Interrupts an mmale run with a signal and checks that it stops cleanly:
exit status 128 + signal, the log says where it stopped, the output holds
the state of that time (a VTU listed last in the PVD, the history up to
it), no temporaries, and the output directory is unlocked (a rerun works).
usage: check_interruption.py MMALE CASE OUTPUT_DIR SIGNAL"""
import glob
import os
import signal
import subprocess
import sys

from read_vtu import read_history, read_pvd


def interrupt(mmale, case, out, sig):
    run = subprocess.Popen([mmale, case, "--output", out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    for line in run.stdout:
        if line.startswith("step 5 "):
            run.send_signal(sig)
            break
    rest = run.communicate(timeout=120)[0]
    return run.returncode, rest


def main():
    mmale, case, out, name = sys.argv[1:5]
    sig = getattr(signal, name)
    code, text = interrupt(mmale, case, out, sig)
    assert code == 128 + sig, f"exit status {code}, expected {128 + sig}:\n{text}"
    with open(os.path.join(out, "mmale.log")) as f:
        log = f.read()
    assert f"interrupted by {name} at t = " in log, log[-500:]
    assert not glob.glob(os.path.join(out, "*.partial")), "temporaries left behind"
    stem = os.path.splitext(os.path.basename(case))[0]
    datasets = read_pvd(os.path.join(out, stem + ".pvd"))
    assert all(os.path.exists(path) for _, path in datasets), "the PVD lists missing files"
    history = read_history(os.path.join(out, "history.csv"))
    assert len(datasets) == 2 and datasets[-1][0] == history["time"][-1] > 0, \
        f"last VTU at t = {datasets[-1][0]}, history to t = {history['time'][-1]}"
    assert len(history["time"]) >= 6, "the history lost the steps before the signal"
    code, text = interrupt(mmale, case, out, sig)  # the directory was unlocked
    assert code == 128 + sig, f"rerun: exit status {code}:\n{text}"
    print(f"{name}: stopped at t = {history['time'][-1]} s, {len(history['time']) - 1} steps, files complete")


if __name__ == "__main__":
    main()
