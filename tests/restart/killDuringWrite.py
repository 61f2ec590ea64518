"""Run granuFoam in the current case and SIGKILL it in the middle of writing
one of the given times: as soon as the time directory appears the process
is stopped (SIGSTOP); if the write's restart-point marker is not there yet
it is killed (SIGKILL), else it goes on to the next time. Prints the time
it killed in and exits 0; exits 1 if the run ended before any kill."""
import os
import signal
import subprocess
import sys

MARKER = "uniform/granuFoamRestartPoint"
targets = sys.argv[1:]
with open("log.granuFoam.killed", "w") as log:
    run = subprocess.Popen(["granuFoam"], stdout=log, stderr=subprocess.STDOUT)
    while targets and run.poll() is None:
        if os.path.isdir(targets[0]):
            os.kill(run.pid, signal.SIGSTOP)
            if not os.path.isfile(os.path.join(targets[0], MARKER)):
                os.kill(run.pid, signal.SIGKILL)
                run.wait()
                present = sorted(os.listdir(targets[0]))
                print(f"killed while writing {targets[0]} (present: {' '.join(present)})")
                sys.exit(0)
            os.kill(run.pid, signal.SIGCONT)
            targets.pop(0)
    run.wait()
print("killDuringWrite: the run ended before it could be killed during a write")
sys.exit(1)
