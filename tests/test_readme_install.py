"""The README's first command, word for word, in a fresh virtual environment: the main job runs
and so does the README's Python block (nothing in it needs an extra the README does not give)."""

import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_readme_install_runs_the_main_job_and_the_python_block(tmp_path):
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    first = re.search(r"```bash\n(.*?)\n```", readme, re.S).group(1)
    assert first == ("python3 -m venv .venv && . .venv/bin/activate && pip install . && "
                     "suspension-tf analyze")  # fmt: skip
    venv = tmp_path / ".venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    pip = subprocess.run([str(venv / "bin" / "pip"), "install", "-q",
                          "--disable-pip-version-check", str(ROOT)],
                         capture_output=True, text=True, cwd=tmp_path)  # fmt: skip
    assert pip.returncode == 0, pip.stderr[-2000:]
    job = subprocess.run([str(venv / "bin" / "suspension-tf"), "analyze"], capture_output=True,
                         text=True, cwd=tmp_path)  # fmt: skip
    assert job.returncode == 0 and "equivalent" in job.stdout, job.stderr
    block = re.search(r"## In Python\n\n```python\n(.*?)```", readme, re.S).group(1)
    script = tmp_path / "readme_block.py"
    script.write_text(block, encoding="utf-8")
    run = subprocess.run([str(venv / "bin" / "python"), str(script)], capture_output=True,
                         text=True, cwd=tmp_path)  # fmt: skip
    assert run.returncode == 0, run.stderr[-3000:]
    assert "m/s^2" in run.stdout and "class C" in run.stdout
