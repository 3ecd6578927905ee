"""The example scripts run and write their PNG files."""
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("matplotlib")
EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
PNG = b"\x89PNG\r\n\x1a\n"


def run(script: str, output: Path) -> str:
    result = subprocess.run([sys.executable, str(EXAMPLES / script), "--output", str(output)],
                            capture_output=True, text=True, cwd=output.parent)
    assert result.returncode == 0, result.stderr
    assert output.read_bytes()[:8] == PNG
    return result.stdout


def test_fig8(tmp_path):
    printed = run("fig8_interface.py", tmp_path / "fig8.png")
    # the mixed elements of Table 1 with their exact fractions (Fig. 7)
    rows = [line.split() for line in printed.splitlines() if line.strip()[:1].isdigit()]
    assert [(int(r[0]), float(r[1])) for r in rows] == [(4, 0.6), (8, 0.775), (9, 0.025), (12, 0.9), (13, 0.1),
                                                        (16, 0.975), (17, 0.225), (21, 0.4)]


def test_triaxial(tmp_path):
    run("triaxial.py", tmp_path / "triaxial.png")
