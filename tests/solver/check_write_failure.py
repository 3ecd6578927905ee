"""A disk that fills during a run: the output file that could not be written
must be the one the error names. A shim (LD_PRELOAD) makes rename() fail with
ENOSPC for the VTU file of the second output time and, from then on, for the
history (as a full disk would); mmale must exit 3 naming the VTU file, and
log separately that the history up to the failure could not be written. (The
history's failure used to replace the original error.)
usage: check_write_failure.py MMALE CASE WORK_DIR C_COMPILER"""
import os
import shutil
import subprocess
import sys

SHIM = r"""
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>

/* rename() fails with ENOSPC for a target containing $FAIL_RENAME, and for
   every target after that one: the disk is full from then on. */
int rename(const char *from, const char *to) {
  static int (*real)(const char *, const char *);
  static int full;
  const char *first = getenv("FAIL_RENAME");
  if (!real) real = (int (*)(const char *, const char *))dlsym(RTLD_NEXT, "rename");
  if (first && strstr(to, first)) full = 1;
  if (full) {
    errno = ENOSPC;
    return -1;
  }
  return real(from, to);
}
"""


def main():
    mmale, case, work, compiler = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    with open(os.path.join(work, "fail_rename.c"), "w") as f:
        f.write(SHIM)
    shim = os.path.join(work, "fail_rename.so")
    subprocess.run([compiler, "-shared", "-fPIC", "-o", shim, os.path.join(work, "fail_rename.c"), "-ldl"], check=True)
    stem = os.path.splitext(os.path.basename(case))[0]
    out = os.path.join(work, "out")
    env = dict(os.environ, LD_PRELOAD=shim, FAIL_RENAME=f"{stem}_0001.vtu")
    run = subprocess.run([mmale, case, "--quiet", "--output", out], env=env, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True, timeout=300)
    assert run.returncode == 3, f"exit {run.returncode}, expected 3:\n{run.stdout}"
    last = run.stdout.strip().splitlines()[-1]
    assert f"{stem}_0001.vtu" in last and "No space left on device" in last, f"the error names another file: {last}"
    with open(os.path.join(out, "mmale.log")) as f:
        log = f.read()
    assert "the history up to the failure could not be written" in log, log[-1000:]
    print(f"the failure names {stem}_0001.vtu; the history's own failure is logged apart")


if __name__ == "__main__":
    main()
