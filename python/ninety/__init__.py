"""ninety: make triangle meshes non-obtuse.

    import numpy as np, ninety
    V2, F2, report = ninety.remesh(V, F, max_angle=90)
    print(report["stop_reason"], ninety.stats(V2, F2)["obtuse"])

V is an (n, 3) float array, F an (m, 3) integer array of 0-based indices
(libigl convention). See docs/api.md for every function and option.
"""
from ._ninety import (Error, __version__, check, read_mesh, remesh, render_svg, stats, validate,
                      write_mesh)

__all__ = ["Error", "__version__", "check", "read_mesh", "remesh", "render_svg", "stats", "validate",
           "write_mesh"]
