"""Baking motion primitives of the simulated PR2 (BakeBot 4.4), checked in the world.

``Primitives(world, motion, camera).run(name, target, destination, params, feedback, canceled)`` runs one
primitive and returns a :class:`PrimitiveResult`. Every primitive is a sequence of motion steps (feedback
once per step). Primitives act on PERCEIVED poses (head camera -> tabletop segmentation -> layout
matching, oven handle in the point cloud); the simulator's ground truth is used only to CHECK the outcome
(particles now in the bowl, door angle, sheet inside the oven, pieces on the board) and to score the
perception. Parameters follow PARAMS.md (AKG names: pouring_angle_max (rad), pouring_duration (s),
radius_fraction_max, repetitions, motion, temperature_c, duration (s), position, tool, ...).

One module per family, each a mixin over :class:`base.PrimitivesBase` (``run()``, dispatch, results,
shared helpers) and :class:`handling.Handling` (perception, grasps, utensils): ``place`` (mise en
place, place), ``pour`` (pour, sprinkle, drain), ``mix``, ``scrape`` (scrape, grease), ``oven``
(preheat, bake, cool, refrigerate, wait; doors and sheet transport in ``appliances``) and ``cut``.
"""
from .base import (ALIASES, CANCELED, CLOCK, CLOCK_DIR, CUT_PRIMITIVES, FAILED, SUCCEEDED, SUPPORTED,
                   UNAVAILABLE, UNSUPPORTED, Canceled, PrimitiveResult, Settings, StepFailed)
from .cut import CutPrimitives
from .mix import MixPrimitives
from .oven import BAKED_COLOUR, OvenPrimitives
from .place import PlacePrimitives
from .pour import PourPrimitives
from .scrape import ScrapePrimitives


class Primitives(PlacePrimitives, PourPrimitives, MixPrimitives, ScrapePrimitives, OvenPrimitives,
                 CutPrimitives):
    """The baking primitives over one world (every family composed)."""


__all__ = ['ALIASES', 'BAKED_COLOUR', 'CANCELED', 'CLOCK', 'CLOCK_DIR', 'CUT_PRIMITIVES', 'FAILED',
           'SUCCEEDED', 'SUPPORTED', 'UNAVAILABLE', 'UNSUPPORTED', 'Canceled', 'PrimitiveResult',
           'Primitives', 'Settings', 'StepFailed']
