"""Running houle for the tools. run_logged(): one run for the validation drivers, started from
the project tree (houle_tools.ROOT), its command line on the first line of its log file and its
output after it; a failure stops the driver with the end of the log and the command that failed."""
import subprocess
import sys
from pathlib import Path

from houle_tools import ROOT


def run_logged(cmd, log, env=None):
    """Runs `cmd` (a list of strings) in the project tree, stdout and stderr into the file `log`
    after a line "$ cmd"; `env` replaces the environment (None: this process's). A non-zero exit
    code writes the last 3000 characters of the log to stderr and exits naming the command."""
    with open(log, "w") as fh:
        fh.write("$ " + " ".join(cmd) + "\n")
        fh.flush()
        r = subprocess.run(cmd, stdout=fh, stderr=subprocess.STDOUT, cwd=ROOT, env=env)
    if r.returncode != 0:
        sys.stderr.write(Path(log).read_text()[-3000:])
        raise SystemExit(f"failed ({r.returncode}): {' '.join(cmd)}")
