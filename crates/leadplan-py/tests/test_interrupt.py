"""Ctrl-C during a long solve: the solve stops within 0.5 s and KeyboardInterrupt is
raised; the setup stays usable. Run in a child process sent a real SIGINT."""

import signal
import subprocess
import sys
import time

CHILD = r"""
import signal, sys, time
import leadplan

# Python's own Ctrl-C handler, also when started with SIGINT ignored (a shell's background
# job): that handler is what raises KeyboardInterrupt.
signal.signal(signal.SIGINT, signal.default_int_handler)
setup = leadplan.Setup("lateral-monkey-3")
print("solving", flush=True)
try:
    # The Uniform strategy needs about 45 s for this seed: the signal ends it first.
    setup.solve(planner="uniform", seed=1, time_limit=600)
except KeyboardInterrupt:
    print("interrupted", time.monotonic(), flush=True)
    again = setup.solve(planner="uniform", seed=1, time_limit=0.2)
    print("usable", again.failure, flush=True)
    raise
print("not interrupted", flush=True)
"""

#: The bound the bindings promise, from the signal to KeyboardInterrupt in the solver's
#: caller.
STOP_WITHIN_S = 0.5


def test_ctrl_c_stops_a_long_solve_with_keyboard_interrupt():
    child = subprocess.Popen(
        [sys.executable, "-c", CHILD],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert child.stdout.readline().strip() == "solving"
        time.sleep(1.5)  # well into the solve
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=30)
    finally:
        child.kill()
    lines = out.splitlines()
    assert lines and lines[0].startswith("interrupted"), (out, err)
    latency = float(lines[0].split()[1]) - sent
    assert 0.0 <= latency < STOP_WITHIN_S, latency
    assert "usable time limit" in out, out
    assert "KeyboardInterrupt" in err
    assert child.returncode in (-signal.SIGINT, 130, 1), child.returncode
