"""ctest "api: python bindings": the ninety module on numpy arrays.

Run from the source root with PYTHONPATH=<build>/python (ctest sets it).
Plain asserts, no pytest needed.
"""
import os
import subprocess
import sys
import tempfile

import numpy as np

# The built package (PYTHONPATH), not the source folder beside this script.
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != HERE]
import ninety  # noqa: E402

ROOT = os.path.dirname(HERE)
FEMUR = os.path.join(ROOT, "data", "dr_femur.obj")


def raises(fn, exc, text=""):
    try:
        fn()
    except exc as e:
        assert text in str(e), f"{text!r} not in {str(e)!r}"
        return str(e)
    raise AssertionError(f"{fn} did not raise {exc.__name__}")


def octahedron():
    V = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=float)
    F = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return V, F


def test_remesh_femur():
    V, F = ninety.read_mesh(FEMUR)
    assert V.shape == (4143, 3) and V.dtype == np.float64
    assert F.shape == (8282, 3) and F.dtype == np.int32
    s = ninety.stats(V, F)
    assert s["obtuse"] == 1035 and s["faces"] == 8282 and len(s["angle_histogram"]) == 18

    passes = []
    V2, F2, report = ninety.remesh(V, F, max_angle=90, threads=1, progress=passes.append)
    assert report["stop_reason"] == "non-obtuse" and report["interrupted"] is False
    assert report["obtuse_in"] == 1035 and report["obtuse_out"] == 0
    assert report["faces_out"] == len(F2) and report["vertices_out"] == len(V2)
    assert set(report["operators"]) == {"relocation", "ejection", "injection", "attractor_ejection",
                                        "repeller_injection"}
    assert len(passes) == report["operator_passes"] and passes[0]["operator"] == "relocation"
    # The clean-up's counts are reported, and sliver_degrees=0 turns the collapses off.
    assert report["sliver_collapses"] >= 0 and report["rigid_flips"] >= 0 and report["smoothing_moves"] > 0
    _, _, no_collapse = ninety.remesh(V, F, threads=1, sliver_degrees=0)
    assert no_collapse["sliver_collapses"] == 0 and no_collapse["obtuse_out"] == 0
    # Within every pass: counts that never go down, and the pass's last report
    # has the operator and the counts the pass then reports.
    within, passes_w = [], []
    _, _, report_w = ninety.remesh(V, F, max_angle=90, threads=1, within_pass=within.append,
                                   progress=passes_w.append)
    assert passes_w == passes and report_w["operator_passes"] == report["operator_passes"]
    for p in passes_w:
        mine = [w for w in within if w["operator_pass"] == p["operator_pass"]]
        assert mine, p
        assert all(a["attempts"] <= b["attempts"] and a["successes"] <= b["successes"] for a, b in zip(mine, mine[1:]))
        assert mine[-1]["operator"] == p["operator"]
        assert (mine[-1]["attempts"], mine[-1]["successes"]) == (p["attempts"], p["successes"])
    assert V2.dtype == np.float64 and F2.dtype == np.int32 and V2.shape[1] == 3 and F2.shape[1] == 3
    assert ninety.stats(V2, F2)["obtuse"] == 0
    c = ninety.check(V, F, V2, F2)
    assert c["ok"], c["violations"]

    # Deterministic; other dtypes and layouts give the same result.
    V3, F3, _ = ninety.remesh(np.asfortranarray(V), F.astype(np.int64), threads=1)
    assert np.array_equal(V3, V2) and np.array_equal(F3, F2)
    assert ninety.stats(V.astype(np.float32), F.astype(np.uint32))["faces"] == len(F)

    # Same result as the command-line program.
    cli = os.environ.get("NINETY_CLI")
    if cli:
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out.obj")
            subprocess.run([cli, "remesh", FEMUR, "-o", out, "--threads", "1", "--quiet"], check=True,
                           stdout=subprocess.DEVNULL)
            Vc, Fc = ninety.read_mesh(out)
            assert np.array_equal(Vc, V2) and np.array_equal(Fc, F2)


def test_options_and_errors():
    V, F = octahedron()
    ninety.validate(V, F)
    V2, F2, report = ninety.remesh(V, F, max_angle=85, min_angle=10, seed=3, schedule="random")
    assert report["passes"] == 0 and report["max_angle_bound"] == 85 and report["min_angle_bound"] == 10
    assert np.array_equal(V2, V) and np.array_equal(F2, F)

    assert issubclass(ninety.Error, ValueError)
    raises(lambda: ninety.remesh(V, F, max_angle=45), ninety.Error, "option max_angle")
    raises(lambda: ninety.remesh(V, F, min_angle=-3), ninety.Error, "option min_angle")
    raises(lambda: ninety.remesh(V, F, schedule="nope"), ninety.Error, "unknown schedule 'nope'")
    raises(lambda: ninety.remesh(V, F, sliver_degrees=31), ninety.Error, "option sliver_degrees")
    # The octahedron's normals turn by 70.5 degrees across every edge.
    _, _, report = ninety.remesh(V, F, feature_angle=60)
    assert report["feature_edges"] == 12 and report["feature_vertices"] == 6
    assert ninety.remesh(V, F)[2]["feature_edges"] == 0
    raises(lambda: ninety.remesh(V, F, feature_angle=-1), ninety.Error, "option feature_angle")
    raises(lambda: ninety.remesh(V, F, vertex_budget=2), ninety.Error, "option vertex_budget")
    raises(lambda: ninety.remesh(V, F, 90), TypeError)  # options are keyword-only
    raises(lambda: ninety.stats(V[:, :2], F), ninety.Error, "n x 3")
    raises(lambda: ninety.stats(V, F.astype(float)), ninety.Error, "integers")
    raises(lambda: ninety.stats(V, F + 10), ninety.Error)
    bad = F.copy()
    bad[0, [0, 1]] = bad[0, [1, 0]]
    msg = raises(lambda: ninety.remesh(V, bad, strict=True), ninety.Error, "inconsistent orientation")
    assert "numbered from 1" in msg
    # By default the flipped face is reoriented, and the report says so.
    _, _, repaired = ninety.remesh(V, bad)
    assert repaired["repairs"]["reoriented_faces"] == 1
    huge = F.astype(np.int64)
    huge[1, 2] = 2**40
    raises(lambda: ninety.validate(V, huge), ninety.Error, "F[1, 2]")
    raises(lambda: ninety.read_mesh("/nonexistent/x.obj"), ninety.Error, "/nonexistent/x.obj")

    # A Python error in the progress callback ends the run and propagates.
    Vf, Ff = ninety.read_mesh(FEMUR)

    def boom(_):
        raise RuntimeError("stop here")

    raises(lambda: ninety.remesh(Vf, Ff, threads=1, progress=boom), RuntimeError, "stop here")
    raises(lambda: ninety.remesh(Vf, Ff, threads=1, within_pass=boom), RuntimeError, "stop here")


def test_files_and_svg():
    V, F = ninety.read_mesh(FEMUR)
    with tempfile.TemporaryDirectory() as d:
        for name in ("m.obj", "m.ply", "m.off"):
            path = os.path.join(d, name)
            ninety.write_mesh(path, V, F)
            V2, F2 = ninety.read_mesh(path)
            assert np.array_equal(V, V2) and np.array_equal(F, F2)
    V2, F2, _ = ninety.remesh(V, F, threads=1)
    svg = ninety.render_svg([(V, F, "before"), (V2, F2, "after")], up="y", title="femur")
    assert svg.startswith("<?xml") and svg.endswith("</svg>\n")
    assert svg.count("<polygon") == len(F) + len(F2)
    assert "1035 obtuse" in svg and f"{len(F2)} triangles, 0 obtuse" in svg
    raises(lambda: ninety.render_svg([(V, F)], up="w"), ninety.Error, "up")


def test_docs_examples():
    """Every ```python block of docs/api.md runs (from the source root)."""
    with open(os.path.join(ROOT, "docs", "api.md"), encoding="utf-8") as f:
        text = f.read()
    blocks = [b.split("```", 1)[0] for b in text.split("```python\n")[1:]]
    assert blocks, "no python example in docs/api.md"
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        for block in blocks:
            exec(compile(block, "docs/api.md", "exec"), {})
    finally:
        os.chdir(cwd)


if __name__ == "__main__":
    for name, fn in sorted(globals().items()):
        if name.startswith("test_") and callable(fn):
            fn()
            print("ok", name)
    sys.exit(0)
