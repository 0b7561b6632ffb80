"""The ordered class list and make_object.

The position of a class in ALL_CLASSES seeds its objects (default_rng([seed, index, i])),
so new classes are only ever appended; CLASSES, the default selection, is the original
five so existing commands keep producing the same files."""

from .aircraft import build_airplane
from .builder import draw_kind, normalize
from .buildings import _BUILDING_KIND_P, BUILDING_KINDS, build_building
from .compact import _COMPACT_KIND_P, COMPACT_KINDS, build_compact
from .ground_vehicles import _CAR_KIND_P, CAR_KINDS, build_car, build_train
from .machinery import _MACHINERY_KIND_P, MACHINERY_KINDS, build_machinery
from .rockets_towers import _TOWER_KIND_P, TOWER_KINDS, build_rocket, build_tower
from .ships import build_watercraft
from .statues import _STATUE_KIND_P, STATUE_KINDS, build_statue

CLASSES = ("airplane", "rocket", "tower", "train", "watercraft")
NEW_CLASSES = ("car", "building", "statue", "compact", "machinery")
ALL_CLASSES = CLASSES + NEW_CLASSES

_BUILDERS = {
    "airplane": build_airplane,
    "rocket": build_rocket,
    "tower": build_tower,
    "train": build_train,
    "watercraft": build_watercraft,
    "car": build_car,
    "building": build_building,
    "statue": build_statue,
    "compact": build_compact,
    "machinery": build_machinery,
}

# Variants a caller may force with make_object(..., kind=...); unforced, each builder draws its
# variant first from the object's rng with these probabilities (so drawn_kind can tell it).
KINDS = {"tower": TOWER_KINDS, "car": CAR_KINDS, "building": BUILDING_KINDS,
         "statue": STATUE_KINDS, "compact": COMPACT_KINDS, "machinery": MACHINERY_KINDS}
_KIND_P = {"tower": _TOWER_KIND_P, "car": _CAR_KIND_P, "building": _BUILDING_KIND_P,
           "statue": _STATUE_KIND_P, "compact": _COMPACT_KIND_P, "machinery": _MACHINERY_KIND_P}


def drawn_kind(cls, rng):
    """The variant make_object(cls, rng) builds (None for classes without KINDS), from a
    Generator in the same state; draws from `rng`, so pass a fresh one, not the object's."""
    if cls not in KINDS:
        return None
    return draw_kind(rng, KINDS[cls], _KIND_P[cls])


def class_index(cls):
    """Index of `cls` in ALL_CLASSES: the middle element of its objects' seed."""
    return ALL_CLASSES.index(cls)


def _finish(builder):
    V, F = builder.mesh()
    return normalize(V), F


def make_airplane(rng):
    """Airliner / fighter / light aircraft: fuselage, nose, swept tapered wings, tail
    (optionally T-tail), 0/2/4 engines.  Returns (V, F)."""
    return _finish(build_airplane(rng))


def make_rocket(rng):
    """Launcher: 1-3 stages, ogive nose, 3-4 fins, optional boosters.  Returns (V, F)."""
    return _finish(build_rocket(rng))


def make_tower(rng):
    """Lattice / solid TV tower, cooling tower, clock tower or water tower.  Returns (V, F)."""
    return _finish(build_tower(rng))


def make_train(rng):
    """1-4 rail cars with locomotive nose, wheels, bogies.  Returns (V, F)."""
    return _finish(build_train(rng))


def make_watercraft(rng):
    """Cargo ship / tanker / warship / passenger ship.  Returns (V, F)."""
    return _finish(build_watercraft(rng))


def make_car(rng):
    """Sedan / hatchback / SUV / van / pickup / sports car / bus / lorry.  Returns (V, F)."""
    return _finish(build_car(rng))


def make_building(rng):
    """House / office block / podium tower / hangar / warehouse / domed hall / church /
    castle.  Returns (V, F)."""
    return _finish(build_building(rng))


def make_statue(rng):
    """Pedestal with a standing figure, bust, equestrian group, animal or abstract
    sculpture made of smooth blobs.  Returns (V, F)."""
    return _finish(build_statue(rng))


def make_compact(rng):
    """Blob / rock / rounded box / superquadric / ring / hollow vessel / vase / fruit /
    teapot / cluster.  Returns (V, F)."""
    return _finish(build_compact(rng))


def make_machinery(rng):
    """Tank farm / vessel skid / pipe rack / tower crane / transformer / containers /
    wind turbine.  Returns (V, F)."""
    return _finish(build_machinery(rng))


def make_object(cls, rng, return_parts=False, kind=None):
    """Generate one object of class `cls` with numpy Generator `rng`; `kind` forces one
    variant of a class listed in KINDS (e.g. "bus" for "car").

    Returns (V, F) float Nx3 / int Mx3; with return_parts=True also a per-face part name list."""
    if cls not in _BUILDERS:
        raise ValueError("unknown class %r (choose from %s)" % (cls, ", ".join(ALL_CLASSES)))
    if kind is None:
        bld = _BUILDERS[cls](rng)
    elif kind in KINDS.get(cls, ()):
        bld = _BUILDERS[cls](rng, kind)
    else:
        raise ValueError("class %r has no kind %r (kinds: %s)"
                         % (cls, kind, ", ".join(KINDS.get(cls, ())) or "none"))
    V, F = _finish(bld)
    if return_parts:
        names = []
        for Vp, Fp, n in bld.parts:
            names.extend([n] * len(Fp))
        return V, F, names
    return V, F
