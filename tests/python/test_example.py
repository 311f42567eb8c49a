"""The documented example (python/examples/walkthrough.py) runs through and says what it did."""
import os
import pathlib
import re
import subprocess
import sys

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "python" / "examples" / "walkthrough.py"


def test_walkthrough_runs_every_step(tmp_path):
    p = subprocess.run([sys.executable, str(EXAMPLE), "--out", str(tmp_path)], capture_output=True, text=True,
                       timeout=300, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    for step in "123456":
        assert any(line.startswith(step + ".") for line in lines), f"step {step} missing:\n{p.stdout}"
    fell = re.search(r"fell ([\d.]+) mm in 0.08 s \(g t\^2/2 = ([\d.]+) mm\)", p.stdout)
    assert fell and abs(float(fell.group(1)) - float(fell.group(2))) < 1.0  # free fall, within 1 mm
    assert "bad.xml:2:" in p.stdout  # the bad scene's message names the line
    assert "force closure True" in p.stdout  # the three-finger grasp of step 6
    assert (tmp_path / "trial" / "result.json").exists() and (tmp_path / "plan" / "plan.json").exists()
