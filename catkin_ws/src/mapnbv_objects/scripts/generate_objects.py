#!/usr/bin/python3
"""Procedural triangle meshes for MAP-NBV test objects.

Default classes: airplane, rocket, tower, train, watercraft; opt-in (--classes or
--all-classes): car, building, statue, compact, machinery.  Every object is a union of
*parts* (lofted tubes, surfaces of revolution, spheroids, boxes, prisms, wings, displaced
icospheres, superquadrics, tori).  Parts may overlap (no booleans), but each part is a
closed, outward oriented (counter-clockwise seen from outside) triangle surface without
degenerate triangles, and parts do not share vertices, so a part is exactly one connected
component of the mesh.

Conventions: Z up, X forward (long axis of airplane / train / ship / car along X), metres.
The object is normalised so that its longest bounding-box side is 1.0, it is centred in X/Y
and rests on z = 0.  Callers rescale.

CLI:
    generate_objects.py --out DIR --per-class N --seed S \
        [--classes airplane,rocket,...|all] [--all-classes] [--format obj|ply] [--check] \
        [--kinds cooling,bus,...] [--jobs N] [--timing]

Module:
    import generate_objects as go
    V, F = go.make_object("airplane", np.random.default_rng(7))
    go.write_obj("a.obj", V, F); errors = go.check_mesh(V, F)

The code lives in the package procedural/ next to this script; only numpy is required.
"""

import argparse
import os
import sys

# The real directory of this file: catkin's devel-space relay execs this source file, and
# the install space copies it next to procedural/, so the package is found in both cases.
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

# Re-exported: this module is the public API (go.make_object, go.check_mesh, ...).
from procedural.builder import Builder, normalize, signed_volume  # noqa: E402,F401
from procedural.catalog import (ALL_CLASSES, CLASSES, KINDS, NEW_CLASSES, class_index, drawn_kind,  # noqa: E402,F401
                                make_airplane, make_building, make_car, make_compact,
                                make_machinery, make_object, make_rocket, make_statue,
                                make_tower, make_train, make_watercraft)
from procedural.generation import LICENCE, check_kinds, generate, timing_table  # noqa: E402,F401
from procedural.mesh_io import (check_mesh, connected_components, read_obj,  # noqa: E402,F401
                                write_obj, write_ply)


def parse_classes(text, all_classes=False):
    """Class list from --classes ("all" = every class) / --all-classes; raises ValueError
    naming unknown classes."""
    if all_classes or text.strip() == "all":
        return list(ALL_CLASSES)
    classes = [c.strip() for c in text.split(",") if c.strip()]
    bad = [c for c in classes if c not in ALL_CLASSES]
    if bad:
        raise ValueError("unknown class(es) %s; choose from %s"
                         % (",".join(bad), ",".join(ALL_CLASSES)))
    return classes


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--per-class", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--classes", default=",".join(CLASSES),
                    help="comma separated subset of: %s, or 'all' (default: %s)"
                    % (",".join(ALL_CLASSES), ",".join(CLASSES)))
    ap.add_argument("--all-classes", action="store_true", help="every class (same as --classes all)")
    ap.add_argument("--kinds", default="",
                    help="comma separated variants (e.g. cooling,bus; see KINDS): only the objects "
                    "of those kinds among the --per-class, with the files of the unfiltered set")
    ap.add_argument("--format", choices=["obj", "ply"], default="obj")
    ap.add_argument("--check", action="store_true",
                    help="validate every mesh (closed, outward, non-degenerate parts); exit 1 on failure")
    ap.add_argument("--jobs", type=int, default=1,
                    help="worker processes (output identical to --jobs 1); 0 = one per CPU")
    ap.add_argument("--timing", action="store_true",
                    help="print a per-class table of generation time per object")
    a = ap.parse_args(argv)
    try:
        classes = parse_classes(a.classes, a.all_classes)
    except ValueError as e:
        ap.error(str(e))
    kinds = [k for k in a.kinds.split(",") if k]
    try:
        check_kinds(kinds, classes)
    except ValueError as e:
        ap.error("--kinds: " + str(e))
    jobs = a.jobs if a.jobs > 0 else (os.cpu_count() or 1)
    entries, failed = generate(a.out, a.per_class, a.seed, classes, a.format, a.check, jobs=jobs,
                               kinds=kinds)
    if a.timing and entries:
        print(timing_table(entries))
    if failed:
        print("%d mesh(es) failed the check" % failed, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
