"""Ctrl-C stops mmm.render: the drawing polls a flag between tiles, which a signal handler's
KeyboardInterrupt sets (python/src/module.cpp, run_interruptibly)."""
import os
import signal
import subprocess
import sys
import textwrap

# The child renders a scene that takes minutes: 4096 x 4096 pixels on one thread under 12000
# stacked quads, drawn back to front so that every layer passes the depth test (about 150 s of
# CPU on the 2-core machine, where 512 x 512 took 2.2 s; the bins take about 200 MB).
CHILD = textwrap.dedent("""
    import sys, traceback
    import mmm
    layers = 12000
    with open("layers.obj", "w") as obj:
        for k in range(layers):
            z = -k / layers
            obj.write("v -1 -1 %g\\nv 1 -1 %g\\nv 1 1 %g\\nv -1 1 %g\\n" % (z, z, z, z))
        for k in range(layers - 1, -1, -1):
            obj.write("f %d %d %d %d\\n" % (4 * k + 1, 4 * k + 2, 4 * k + 3, 4 * k + 4))
    scene = {"mesh_a": "layers.obj", "size": [4096, 4096], "threads": 1,
             "camera": {"eye": [0, 0, 2.5], "target": [0, 0, 0], "fovy": 60}}
    print("rendering", flush=True)
    try:
        mmm.render(scene)
    except KeyboardInterrupt as e:
        # Where it was raised: the line of the mmm.render call, not the print before it.
        print("KeyboardInterrupt at: " + traceback.extract_tb(e.__traceback__)[-1].line, flush=True)
        sys.exit(3)
    print("finished", flush=True)
""")


def test_ctrl_c_interrupts_a_render(tmp_path):
    child = subprocess.Popen([sys.executable, "-c", CHILD], cwd=tmp_path, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=dict(os.environ))
    try:
        assert child.stdout.readline() == "rendering\n"
        # Give the call time to get into the drawing (the outcome is asserted, not this wait):
        # a SIGINT before the call would be raised at another line, which the assert catches.
        try:
            child.wait(timeout=3)
        except subprocess.TimeoutExpired:
            pass
        child.send_signal(signal.SIGINT)
        # Generous, and still well short of the whole render: an interrupted one ends at the
        # next tile once the 50 ms check has seen the signal.
        out, err = child.communicate(timeout=60)
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert child.returncode == 3, (out, err)
    # Raised inside the compiled render (the innermost Python line is the call into it).
    assert out.startswith("KeyboardInterrupt at: return _mmm.render("), (out, err)
