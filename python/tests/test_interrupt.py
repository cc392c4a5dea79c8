"""Ctrl-C stops qmp.plan: SIGINT sent to a process planning a hard problem
with a long time limit raises KeyboardInterrupt there, long before the limit."""
import os
import signal
import subprocess
import sys
import textwrap

CHILD = textwrap.dedent(
    """
    import signal, sys, time
    import qmp
    # As in an interactive session, even where the parent ignores SIGINT.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    problem = qmp.load(sys.argv[1])
    entered = None
    try:
        print("planning", flush=True)
        entered = time.monotonic()
        result = qmp.plan(problem, time_limit=600, seed=1)
        print("finished:", result.status, flush=True)
    except KeyboardInterrupt:
        if entered is not None:
            print("interrupted after %.3f s" % (time.monotonic() - entered), flush=True)
    """
)


def hard_problem(root, folder):
    """The double L in bounds of +-1e5 m (motions of up to 866,000 checks): no
    path within minutes."""
    text = (root / "examples" / "double_l.yaml").read_text()
    text = text.replace("urdf: double_l.urdf", "urdf: " + str(root / "examples" / "double_l.urdf"))
    text = text.replace(
        "bounds: {min: [-8, -8, -4], max: [8, 8, 4]}",
        "bounds: {min: [-1e5, -1e5, -1e5], max: [1e5, 1e5, 1e5]}",
    )
    text = text.replace("  seed: 1", "  seed: 1\n  motion_resolution: 0.4")
    assert "1e5" in text and "motion_resolution" in text
    path = folder / "hard.yaml"
    path.write_text(text)
    return path


def test_sigint_stops_plan_with_keyboard_interrupt(root, tmp_path):
    env = dict(os.environ)
    proc = subprocess.Popen(
        [sys.executable, "-c", CHILD, str(hard_problem(root, tmp_path))],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        assert proc.stdout.readline().strip() == "planning"
        # Let it get well into planning, then press Ctrl-C.
        try:
            proc.wait(timeout=1.0)
        except subprocess.TimeoutExpired:
            pass
        assert proc.poll() is None, "the plan ended before it was interrupted"
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert "interrupted after" in out, (out, err)
    assert proc.returncode == 0, err
