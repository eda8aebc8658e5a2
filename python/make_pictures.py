"""Before/after pictures for docs/pictures/: a few meshes with obtuse triangles
in red, drawn by ninety.render_svg (orthographic, painter's algorithm).

    PYTHONPATH=build/python python3 python/make_pictures.py --cli build/ninety

The meshes come from `ninety gen` (deterministic). Every remesh uses one thread and the default seed, so the
pictures are reproducible.
"""
import argparse
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:] = [p for p in sys.path if os.path.abspath(p or ".") != HERE]
import ninety  # noqa: E402

ROOT = os.path.dirname(HERE)

# name, source (a bundled file or a `ninety gen` kind), size, camera, caption
# (data/dr_femur.obj would make a 1.3 MB picture: one polygon per triangle.)
MESHES = [
    ("sphere", "gen:sphere", 1500, dict(azimuth=30, elevation=25, up="y"), "marching-cubes sphere"),
    ("torus", "gen:torus", 1500, dict(azimuth=20, elevation=45, up="y"), "marching-cubes torus"),
    ("planar_holes", "gen:planar-holes", 1500, dict(azimuth=0, elevation=90, up="z"),
     "planar star with two holes (Delaunay)"),
    ("hemisphere", "gen:hemisphere", 1500, dict(azimuth=30, elevation=35, up="z"), "open hemisphere"),
]


def load(source, size, cli, tmp):
    if source.startswith("gen:"):
        path = os.path.join(tmp, source[4:] + ".obj")
        subprocess.run([cli, "gen", source[4:], "--size", str(size), "-o", path], check=True,
                       stdout=subprocess.DEVNULL)
        return ninety.read_mesh(path)
    return ninety.read_mesh(os.path.join(ROOT, source))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default=os.path.join(ROOT, "build", "ninety"), help="the ninety program (for gen)")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "pictures"))
    ap.add_argument("--only", nargs="*", help="names to draw (default: all)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for name, source, size, camera, caption in MESHES:
            if args.only and name not in args.only:
                continue
            V, F = load(source, size, args.cli, tmp)
            V2, F2, report = ninety.remesh(V, F, threads=1, time_limit=120)
            svg = ninety.render_svg([(V, F, "before"), (V2, F2, "after ninety.remesh")], title=caption,
                                    panel_width=440, panel_height=400, **camera)
            path = os.path.join(args.out, name + ".svg")
            with open(path, "w", encoding="utf-8") as f:
                f.write(svg)
            print(f"{path}: {report['obtuse_in']} obtuse of {report['faces_in']} -> {report['obtuse_out']} of "
                  f"{report['faces_out']}, min angle {report['min_angle_in']:.3f} -> {report['min_angle_out']:.3f}, "
                  f"{report['seconds']:.2f} s ({report['stop_reason']}), {len(svg) // 1024} KiB")


if __name__ == "__main__":
    main()
