"""examples/plan.py keeps working."""
import subprocess
import sys

from conftest import ROOT


def test_example_runs():
    done = subprocess.run([sys.executable, str(ROOT / "examples" / "plan.py"), "--first", "5"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "optimal costs" in done.stdout
