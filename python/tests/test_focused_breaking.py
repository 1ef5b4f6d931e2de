"""Tests of the breaking rules of houle_tools.validation.focused on synthetic inputs whose answer
is known:
overturned_columns() (water over air: a column 2 dx wide whose particles leave a vertical gap of
more than 3 dx with at least 3 particles above it) and classify() (the impact type from the
breaking onset, the crest ratio and the distance of the onset to the wall; docstring there and
docs/validation/solitary.md).

    PYTHONPATH=python /usr/bin/python3 -m pytest python/tests/test_focused_breaking.py
"""

import unittest

import numpy as np

from houle_tools.validation.focused import classify, overturned_columns

DX = 0.01


def lattice(x0, x1, z0, z1, dx=DX):
    """Particles at (i + 1/2) dx of the box [x0, x1] x [z0, z1], as a [[fluid]] box places them."""
    xs = np.arange(x0 + 0.5 * dx, x1, dx)
    zs = np.arange(z0 + 0.5 * dx, z1, dx)
    return np.array([(x, z) for x in xs for z in zs])


# Still water 0.1 m deep (10 layers) from x = 0 to 1 m.
WATER = lattice(0.0, 1.0, 0.0, 0.1)


def with_lip(gap_layers, rows, x0=0.50, x1=0.56):
    """The still water with a block of `rows` layers over x0..x1 whose lowest particles lie
    gap_layers dx above the water's top particles (the gap between the two is gap_layers dx)."""
    z_top = 0.1 - 0.5 * DX  # the top layer of the water
    z0 = z_top + gap_layers * DX - 0.5 * DX
    lip = lattice(x0, x1, z0, z0 + rows * DX)
    return np.vstack([WATER, lip])


class OverturnedColumns(unittest.TestCase):
    def test_still_water_has_none(self):
        self.assertEqual(overturned_columns(WATER, DX, 0.0, 1.0), [])

    def test_crest_over_a_wide_gap_is_found_where_it_is(self):
        # A lip of 4 layers 5 dx above the water over x = 0.50..0.56 m: the columns 2 dx wide
        # whose centres are 0.51, 0.53 and 0.55 m, with the gap from the water's top layer
        # (0.095 m) to the lip's lowest (0.145 m).
        found = overturned_columns(with_lip(5, 4), DX, 0.0, 1.0)
        self.assertEqual([round(x, 6) for x, _, _ in found], [0.51, 0.53, 0.55])
        for _, z_lo, z_hi in found:
            self.assertAlmostEqual(z_lo, 0.095, places=9)
            self.assertAlmostEqual(z_hi, 0.145, places=9)

    def test_gap_of_three_dx_or_less_is_not_air(self):
        # The rule is a gap of more than 3 dx: 2.9 dx is interior disorder, 3.1 dx is air.
        self.assertEqual(overturned_columns(with_lip(2.9, 4), DX, 0.0, 1.0), [])
        self.assertEqual(len(overturned_columns(with_lip(3.1, 4), DX, 0.0, 1.0)), 3)

    def test_splash_of_two_particles_is_not_a_crest(self):
        # One layer of a 2 dx column holds 2 particles above the gap: splash, not water over
        # air; two layers hold 4 (at least 3 needed).
        self.assertEqual(overturned_columns(with_lip(5, 1), DX, 0.0, 1.0), [])
        self.assertEqual(len(overturned_columns(with_lip(5, 2), DX, 0.0, 1.0)), 3)

    def test_three_particles_above_the_gap_count(self):
        # One column with exactly 3 particles over the gap, the fewest the rule accepts.
        lip = np.array([[0.505, 0.2], [0.515, 0.2], [0.505, 0.21]])
        found = overturned_columns(np.vstack([WATER, lip]), DX, 0.0, 1.0)
        self.assertEqual([round(x, 6) for x, _, _ in found], [0.51])
        self.assertEqual(overturned_columns(np.vstack([WATER, lip[:2]]), DX, 0.0, 1.0), [])

    def test_columns_outside_the_range_are_ignored(self):
        pos = with_lip(5, 4)
        self.assertEqual(overturned_columns(pos, DX, 0.6, 1.0), [])
        self.assertEqual(overturned_columns(pos, DX, 0.0, 0.5), [])
        self.assertEqual([round(x, 6) for x, _, _ in overturned_columns(pos, DX, 0.52, 0.54)],
                         [0.53])

    def test_a_detached_drop_alone_is_not_a_column(self):
        # A column of fewer than 4 particles is not looked at: 3 particles high above nothing.
        drop = np.array([[2.005, 0.3], [2.015, 0.3], [2.005, 0.31]])
        self.assertEqual(overturned_columns(np.vstack([WATER, drop]), DX, 0.0, 3.0), [])


def facts(**kw):
    """The inputs of classify(): a wall at 2 m, the pressure peak at 2.2 s, the defaults of an
    unbroken wave; keyword arguments override."""
    f = dict(t_break=None, x_break=None, h_break=None, wall_x=2.0, t_peak=2.2,
             crest_ratio_max=0.5, overturned_at_wall_at_peak=False)
    f.update(kw)
    return f


class Classify(unittest.TestCase):
    def test_no_breaking_low_crest_ratio_is_slosh(self):
        self.assertEqual(classify(facts(crest_ratio_max=0.79)), ("slosh (no breaking)", False))

    def test_no_breaking_crest_ratio_from_0_8_is_flip_through(self):
        self.assertEqual(classify(facts(crest_ratio_max=0.8)), ("flip-through", False))
        self.assertEqual(classify(facts(crest_ratio_max=1.2)), ("flip-through", False))

    def test_breaking_after_the_peak_does_not_count(self):
        f = facts(t_break=2.25, x_break=1.99, h_break=0.1, crest_ratio_max=0.9)
        self.assertEqual(classify(f), ("flip-through", False))
        f["crest_ratio_max"] = 0.3
        self.assertEqual(classify(f), ("slosh (no breaking)", False))

    def test_breaking_close_to_the_wall_hits_it_with_the_crest(self):
        # Onset 1.9 breaker heights before the wall (the documented rule: x_w - x_b < 2 H_b):
        # the jet lands on it.
        h_b = 0.1
        f = facts(t_break=2.1, x_break=2.0 - 1.9 * h_b, h_break=h_b)
        self.assertEqual(classify(f), ("overturning crest hits the wall", True))
        f["t_break"] = f["t_peak"]  # breaking at the peak's snapshot is before it
        self.assertEqual(classify(f), ("overturning crest hits the wall", True))

    def test_breaking_far_from_the_wall_is_broken_before_it(self):
        h_b = 0.1
        f = facts(t_break=1.9, x_break=2.0 - 2.1 * h_b, h_break=h_b)
        self.assertEqual(classify(f), ("broken before the wall", False))

    def test_overturned_column_at_the_wall_at_the_peak_is_a_crest_impact(self):
        h_b = 0.1
        f = facts(t_break=1.9, x_break=2.0 - 6 * h_b, h_break=h_b,
                  overturned_at_wall_at_peak=True)
        self.assertEqual(classify(f), ("overturning crest hits the wall", True))

