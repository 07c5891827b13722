"""Tests of the reports' rules on made-up inputs with known answers: the error rule, the
verdicts and the fits (stats.py), the points' names (naming.py) and numbers (points.py), the
number formats and the tables (tables.py), the figures' data files (figures.py), the numbers
read from archived series and series files read as text (series.py). Run by ctest
(workflow.ReportStatisticsRules) as python3 test_stats.py."""

import math
import os
import shutil
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import claims  # noqa: E402
import figures  # noqa: E402
import naming  # noqa: E402
import points  # noqa: E402
import series  # noqa: E402
import stats  # noqa: E402
import tables  # noqa: E402


class Stats(unittest.TestCase):
    def test_conjecture_verdict(self):
        # M = 4 (3 dof, t = 3.182): -1.9 +- 0.05 holds -2 (interval -2.06..-1.74), not -1.43
        self.assertTrue(stats.conjecture_verdict(-1.9, 0.05, 3, -2, -1.43).startswith("supports"))
        # -1.41 +- 0.194: interval -2.03..-0.79 holds both
        v = stats.conjecture_verdict(-1.41, 0.194, 3, -2, -1.43)
        self.assertTrue(v.startswith("not resolved"), v)
        self.assertIn("-2.03..-0.79", v)
        # -1.5 +- 0.1: interval -1.82..-1.18 excludes -2
        self.assertTrue(stats.conjecture_verdict(-1.5, 0.1, 3, -2, -1.43).startswith("against"))
        self.assertEqual(stats.conjecture_verdict(None, 0.1, 3, -2, -1.43), "not run yet")

    def test_side_of(self):
        # 9 dof, t = 2.262: 0.8 +- 0.05 spans 0.687..0.913, below 0.95
        self.assertEqual(stats.side_of(0.8, 0.05, 9, 0.95), "below")
        # 1.0 +- 0.02: 0.955..1.045, at or above
        self.assertEqual(stats.side_of(1.0, 0.02, 9, 0.95), "not below")
        # 0.9 +- 0.05: 0.787..1.013 holds 0.95
        self.assertEqual(stats.side_of(0.9, 0.05, 9, 0.95), "not resolved")
        # the same at 1 dof (t = 12.7) is not resolved; no error, no verdict
        self.assertEqual(stats.side_of(0.8, 0.05, 1, 0.95), "not resolved")
        self.assertEqual(stats.side_of(0.8, None, 9, 0.95), "not resolved")

    def test_t_quantiles(self):
        self.assertAlmostEqual(stats.t975(1), 12.706)
        self.assertAlmostEqual(stats.t975(9), 2.262)
        self.assertAlmostEqual(stats.t975(1000), 1.960)
        with self.assertRaises(ValueError):
            stats.t975(0)

    def test_segment_error(self):
        self.assertEqual(stats.segment_error(0.2, 4), (0.1, 3))
        self.assertEqual(stats.segment_error(0.2, 1), (None, 0))

    def test_combine_runs(self):
        # one run: segment SD / sqrt(M), M - 1 dof, no run SD
        self.assertEqual(stats.combine_runs([(-1.0, 0.2, 4)]), (-1.0, 0.1, 3, None, 1))
        # two runs that agree: the error of the mean of their 20 segments, 18 dof
        m, e, dof, sd, n = stats.combine_runs([(-1.0, 0.05, 10), (-1.02, 0.05, 10)])
        self.assertAlmostEqual(m, -1.01)
        self.assertAlmostEqual(e, 0.05 / math.sqrt(20))
        self.assertEqual((dof, n), (18, 2))
        self.assertAlmostEqual(sd, 0.02 / math.sqrt(2))
        # two runs far apart: the spread over runs wins, 1 dof
        m, e, dof, sd, n = stats.combine_runs([(-1.0, 0.05, 10), (-1.4, 0.05, 10)])
        self.assertAlmostEqual(e, sd / math.sqrt(2))
        self.assertEqual(dof, 1)
        self.assertEqual(stats.combine_runs([]), (None, None, 0, None, 0))

    def test_combine_estimates(self):
        # two runs that agree: sqrt(e1^2 + e2^2) / 2, their dof summed
        m, e, dof, sd, n = stats.combine_estimates([(0.07, 0.003, 17), (0.071, 0.004, 17)])
        self.assertAlmostEqual(m, 0.0705)
        self.assertAlmostEqual(e, 0.005 / 2)
        self.assertEqual((dof, n), (34, 2))
        # far apart: the SD over runs / sqrt(2), 1 dof
        m, e, dof, sd, n = stats.combine_estimates([(0.074, 0.001, 17), (0.082, 0.001, 17)])
        self.assertAlmostEqual(e, 0.004)
        self.assertEqual(dof, 1)
        # a run without an error: the mean alone
        self.assertEqual(stats.combine_estimates([(1.0, None, 0), (2.0, 0.1, 3)])[:3],
                         (1.5, None, 0))
        self.assertEqual(stats.combine_estimates([]), (None, None, 0, None, 0))
        # combine_runs is combine_estimates on each run's segment error
        runs = [(-1.0, 0.05, 10), (-1.3, 0.07, 4)]
        self.assertEqual(stats.combine_runs(runs), stats.combine_estimates(
            [(a, sd / math.sqrt(M), M - 1) for a, sd, M in runs]))

    def test_verdict_uses_students_t(self):
        # 3 sigma off: differs with 10 segments (t = 2.26), agrees with 2 (t = 12.7)
        self.assertTrue(stats.verdict(-1.3, 0.1, 9, -1.0).startswith("differs"))
        self.assertTrue(stats.verdict(-1.3, 0.1, 1, -1.0).startswith("agrees"))
        # the reference's error adds in quadrature: 0.3 / hypot(0.1, 0.1) = 2.1 sigma < 2.26
        self.assertTrue(stats.verdict(-1.3, 0.1, 9, -1.0, 0.1).startswith("agrees"))
        self.assertEqual(stats.verdict(None, 0.1, 9, -1.0), "not run yet")

    def test_difference_verdict(self):
        self.assertTrue(stats.difference_verdict(-0.057, 0.186, 9).startswith("not resolved"))
        self.assertTrue(stats.difference_verdict(-0.5, 0.1, 9).startswith("resolved: negative"))

    def test_weighted_fit_recovers_a_line_and_a_parabola(self):
        xs = [0.0, 1.0, 2.0, 3.0, 4.0]
        ys = [1.0 + 2.0 * x for x in xs]
        coef, chi2, dof = stats.weighted_fit(xs, ys, [0.1] * 5, 1)
        self.assertAlmostEqual(coef[0], 1.0)
        self.assertAlmostEqual(coef[1], 2.0)
        self.assertAlmostEqual(chi2, 0.0)
        self.assertEqual(dof, 3)
        ys = [0.5 - x + 0.25 * x * x for x in xs]
        coef, chi2, dof = stats.weighted_fit(xs, ys, [1.0, 2.0, 1.0, 0.5, 1.0], 2)
        for got, want in zip(coef, [0.5, -1.0, 0.25]):
            self.assertAlmostEqual(got, want)
        # one point off by 3 errors: chi2 = 9 less what the fit absorbs, > 0
        ys2 = list(ys)
        ys2[2] += 3.0
        _, chi2, _ = stats.weighted_fit(xs, ys2, [1.0] * 5, 2)
        self.assertGreater(chi2, 1.0)

    def test_weighted_fit_xy_weighs_x_errors_through_the_slope(self):
        xs = [0.0, 1.0, 2.0, 3.0, 4.0]
        ys = [1.0 + 2.0 * x for x in xs]
        ys[1] += 0.3
        ys[3] -= 0.3
        # no x errors: weighted_fit itself
        coef, chi2, dof, eff = stats.weighted_fit_xy(xs, ys, [0.0] * 5, [0.1] * 5, 1)
        c0, chi0, dof0 = stats.weighted_fit(xs, ys, [0.1] * 5, 1)
        self.assertEqual(dof, dof0)
        self.assertAlmostEqual(chi2, chi0)
        for a, b in zip(coef, c0):
            self.assertAlmostEqual(a, b)
        # x errors of 0.2 on the fitted line, slope b = 2 - 0.6 / 10 = 1.94: each point's
        # effective error is hypot(0.1, 0.2 b), equal for all points, so the line stays and chi2
        # shrinks by 0.1^2 / (0.1^2 + (0.2 b)^2)
        b = 1.94
        self.assertAlmostEqual(c0[1], b)
        coef, chi2, dof, eff = stats.weighted_fit_xy(xs, ys, [0.2] * 5, [0.1] * 5, 1)
        for a, c in zip(coef, c0):
            self.assertAlmostEqual(a, c)
        self.assertAlmostEqual(chi2, chi0 * 0.01 / (0.01 + (0.2 * b) ** 2))
        for e in eff:
            self.assertAlmostEqual(e, math.hypot(0.1, 0.2 * b))
        # on a flat curve x errors cost nothing
        flat = [1.0, 1.1, 0.9, 1.0, 1.05]
        _, chi_f, _, eff = stats.weighted_fit_xy(xs, flat, [5.0] * 5, [0.1] * 5, 0)
        _, chi_f0, _ = stats.weighted_fit(xs, flat, [0.1] * 5, 0)
        self.assertAlmostEqual(chi_f, chi_f0)

    def test_consistent(self):
        self.assertTrue(stats.consistent(3.0, 3))
        self.assertFalse(stats.consistent(30.0, 3))
        self.assertFalse(stats.consistent(0.0, 0))


    def test_sigmas_agrees_resolved(self):
        # 0.3 off with errors 0.1 and 0.1 in quadrature: 2.12 sigma
        self.assertAlmostEqual(stats.sigmas(-1.3, 0.1, -1.0, 0.1), 0.3 / math.sqrt(0.02))
        self.assertAlmostEqual(stats.sigmas(-1.3, 0.1, -1.0), 3.0)
        # 3 sigma: inside t = 4.30 (2 dof), outside t = 2.26 (9 dof) and 1.96 (many)
        self.assertTrue(stats.agrees(-1.3, 0.1, 2, -1.0))
        self.assertFalse(stats.agrees(-1.3, 0.1, 9, -1.0))
        self.assertFalse(stats.agrees(-1.3, 0.1, stats.MANY, -1.0))
        self.assertAlmostEqual(stats.t975(stats.MANY), 1.960)
        # a difference of 2 errors: resolved with many dof (1.96), not with 9 (2.26)
        self.assertTrue(stats.resolved(-0.2, 0.1, stats.MANY))
        self.assertFalse(stats.resolved(-0.2, 0.1, 9))
        self.assertFalse(stats.resolved(0.0, 0.1, stats.MANY))

    def test_sign_verdict(self):
        self.assertEqual(stats.sign_verdict(0.5, 0.1, 9), "agrees")        # 5 > 2.26
        self.assertEqual(stats.sign_verdict(0.2, 0.1, 9), "not resolved")  # 0 < 2 < 2.26
        self.assertEqual(stats.sign_verdict(-0.2, 0.1, 9), "differs")
        self.assertEqual(stats.sign_verdict(0.0, 0.1, 9), "differs")

    def test_constancy(self):
        # equal values: chi2 = 0, consistent; two values 10 errors apart: chi2 = 50, not
        self.assertEqual(stats.constancy([-1.0, -1.0, -1.0], [0.1, 0.2, 0.1]), (0.0, 2, True))
        chi2, dof, one = stats.constancy([0.0, 1.0], [0.1, 0.1])
        self.assertAlmostEqual(chi2, 50.0)
        self.assertEqual((dof, one), (1, False))
        # about the weighted mean: 0 (error 0.1) and 3 (error 0.2) have the mean 0.6
        chi2, _, _ = stats.constancy([0.0, 3.0], [0.1, 0.2])
        mean = (0.0 / 0.01 + 3.0 / 0.04) / (1 / 0.01 + 1 / 0.04)
        self.assertAlmostEqual(mean, 0.6)
        self.assertAlmostEqual(chi2, 0.6 ** 2 / 0.01 + 2.4 ** 2 / 0.04)

    def test_power_law_slope(self):
        # S = 5 f^-1.5 on every frequency: the slope exactly, no residual
        rows = [(f, 5 * f ** -1.5) for f in (0.001 * k for k in range(1, 200))]
        b, se = stats.power_law_slope(rows, 0.01, 0.1)
        self.assertAlmostEqual(b, -1.5)
        self.assertAlmostEqual(se, 0.0)
        # the bounds are widened by a relative 1e-8 (the tables hold 10 digits): rows a relative
        # 1e-9 or less outside count, rows 1e-5 outside do not
        near = [(0.999999999e-2, 1.0), (2e-2, 0.5), (4.0000000004e-2, 0.25)]
        self.assertAlmostEqual(stats.power_law_slope(near, 1e-2, 4e-2)[0], -1.0, places=6)
        far = [(0.99999e-2, 1.0), (2e-2, 0.5), (4e-2, 0.25)]
        self.assertEqual(stats.power_law_slope(far, 1e-2, 4e-2), (None, None))
        # fewer than 3 rows in the range, and S <= 0 left out
        self.assertEqual(stats.power_law_slope(rows, 0.01, 0.011), (None, None))
        self.assertEqual(stats.power_law_slope([(1, 1), (2, 0), (3, -1)], 1, 3), (None, None))
        # scatter about a line: the standard error from the residuals, n - 2 dof
        rows = [(math.exp(x), math.exp(2 * x + d)) for x, d in ((0, 0.1), (1, -0.1), (2, 0.1),
                                                                 (3, -0.1))]
        b, se = stats.power_law_slope(rows, 1, math.exp(3))
        xs, ys = [0, 1, 2, 3], [0.1, 1.9, 4.1, 5.9]
        mx, my = 1.5, sum(ys) / 4
        sxx = sum((x - mx) ** 2 for x in xs)
        slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
        res = sum((y - my - slope * (x - mx)) ** 2 for x, y in zip(xs, ys))
        self.assertAlmostEqual(b, slope)
        self.assertAlmostEqual(se, math.sqrt(res / 2 / sxx))

    def test_weighted_slope(self):
        # y = 0.1 + 0.05 x exactly: the slope, and the error 1/sqrt(sum w (x - mean x)^2)
        xs, errs = [-2.0, 0.0, 2.0], [0.1, 0.1, 0.1]
        slope, se = stats.weighted_slope(xs, [0.1 + 0.05 * x for x in xs], errs)
        self.assertAlmostEqual(slope, 0.05)
        self.assertAlmostEqual(se, 1 / math.sqrt(100 * 8))
        # a point with a huge error counts for nothing
        slope, _ = stats.weighted_slope([0.0, 1.0, 2.0], [0.0, 1.0, 100.0], [0.01, 0.01, 1e6])
        self.assertAlmostEqual(slope, 1.0, places=6)


def summary(alpha, segment_sd, segments, name="x_top"):
    """A made-up summary.json of a point with one spectrum."""
    return {"spectrum": {name: {"alpha": alpha, "alpha_segment_sd": segment_sd,
                                "segments": segments}}}


class Naming(unittest.TestCase):
    """naming.py: the names the Snakefile gives setups and points, and reads back."""

    def test_a_point_id_reads_back(self):
        p = dict(engine="dem", coulomb="freeze-growth", diameters="classes", T=0.5, H=20.0,
                 seed=3, segments=4, floor=160, Ts=40000.0)
        pid = naming.point_id(p, 10000.0)
        self.assertEqual(pid, "dem_freeze-growth_classes_w160/T0.5_H20_s3_M4_Ts40000")
        setup, point = pid.split("/")
        self.assertEqual(naming.parse_setup(setup), dict(engine="dem", coulomb="freeze-growth",
                                                         diameters="classes", floor=160))
        self.assertEqual(naming.parse_point(point, 10000.0),
                         dict(T="0.5", H="20", seed="3", M=4, Ts=40000.0))
        # the paper's floor and the config's segment length add nothing to the name
        p.update(floor=naming.FLOOR, Ts=40000.0)
        self.assertEqual(naming.point_id(p, 40000.0), "dem_freeze-growth_classes/T0.5_H20_s3_M4")
        self.assertEqual(naming.parse_setup("lammps_truncate_continuous")["floor"], naming.FLOOR)
        self.assertEqual(naming.parse_point("T2_H20_s1_M10", 2500.0)["Ts"], 2500.0)
        for bad in ("dem_truncate", "mpm_truncate_classes", "dem_truncate_classes_w"):
            self.assertRaises(ValueError, naming.parse_setup, bad)
        self.assertRaises(ValueError, naming.parse_point, "T2_H20_s1", 10000.0)

    def test_expand_groups_merges_a_point_and_keeps_its_energies(self):
        g = dict(engine="dem", coulomb="truncate", diameters="continuous", T=[2], H=[20],
                 seeds=[1], segments=4)
        ps = naming.expand_groups([dict(g, name="a", archive_energies=False),
                                   dict(g, name="b", floor=[80, 40]),
                                   dict(g, name="c", archive_energies=False, floor=[40])], 10000.0)
        self.assertEqual([(naming.point_id(p, 10000.0), p["group"], p["energies"]) for p in ps],
                         [("dem_truncate_continuous/T2_H20_s1_M4", "a", True),
                          ("dem_truncate_continuous_w40/T2_H20_s1_M4", "b", True)])
        self.assertRaises(ValueError, naming.expand_groups, [dict(g, name="x", engine="lammps",
                                                                  coulomb="freeze")], 10000.0)
        self.assertRaises(ValueError, naming.expand_groups, [dict(g, name="x", floor=[1])],
                          10000.0)


class Points(unittest.TestCase):
    def test_fnum(self):
        self.assertEqual(points.fnum(2), "2")
        self.assertEqual(points.fnum(2.0), "2")
        self.assertEqual(points.fnum("20"), "20")
        self.assertEqual(points.fnum(0.5), "0.5")

    def test_expand_names_points_as_the_snakefile(self):
        cfg = {"segment_length": 10000, "groups": [
            {"name": "a", "engine": "dem", "coulomb": "truncate", "diameters": "continuous",
             "T": [2, 20.0], "H": [20], "seeds": [1], "segments": 10},
            {"name": "dup", "engine": "dem", "coulomb": "truncate", "diameters": "continuous",
             "T": [2], "H": [20], "seeds": [1], "segments": 10},
            {"name": "w", "engine": "dem", "coulomb": "truncate", "diameters": "continuous",
             "floor": [40, 80], "T": [5], "H": [20], "seeds": [1], "segments": 4},
            {"name": "Ts", "engine": "dem", "coulomb": "truncate", "diameters": "continuous",
             "T": [160], "H": [20], "seeds": [1], "segments": 4, "segment_length": 40000}]}
        ps = points.expand(cfg)
        self.assertEqual([p["pid"] for p in ps], [
            "dem_truncate_continuous/T2_H20_s1_M10",
            "dem_truncate_continuous/T20_H20_s1_M10",
            "dem_truncate_continuous_w40/T5_H20_s1_M4",
            "dem_truncate_continuous/T5_H20_s1_M4",
            "dem_truncate_continuous/T160_H20_s1_M4_Ts40000"])
        self.assertEqual(ps[0]["group"], "a")  # the first group that names a point keeps it
        self.assertEqual((ps[2]["setup"], ps[2]["floor"]), ("dem_truncate_continuous_w40", 40))
        self.assertEqual((ps[4]["Ts"], ps[4]["T"], ps[4]["M"]), (40000.0, 160.0, 4))

    def test_find(self):
        ps = [dict(setup="a", T=2.0, H=20.0), dict(setup="a", T=20.0, H=20.0),
              dict(setup="b", T=2.0, H=20.0)]
        self.assertEqual(points.find(ps, setup="a", T=2, H="20"), [ps[0]])
        self.assertEqual(len(points.find(ps, H=20)), 3)

    def test_alpha_uses_the_error_rule(self):
        p = {"summary": summary(-1.2, 0.4, 16)}
        self.assertEqual(points.alpha(p), (-1.2, 0.1, 15))
        self.assertEqual(points.alpha({"summary": None}), (None, None, 0))
        self.assertEqual(points.alpha_of({"alpha": None}), (None, None, 0))
        k = {"summary": summary(-1.5, 0.2, 4, "K")}
        self.assertEqual(points.alpha(k, "K"), (-1.5, 0.1, 3))

    def test_combine_is_combine_runs(self):
        ps = [{"summary": summary(-1.0, 0.05, 10)}, {"summary": summary(-1.4, 0.05, 10)},
              {"summary": None}]
        self.assertEqual(points.combine(ps),
                         stats.combine_runs([(-1.0, 0.05, 10), (-1.4, 0.05, 10)]))
        self.assertEqual(points.combine([{"summary": None}]), (None, None, 0, None, 0))

    def test_fit_ranges(self):
        r = points.fit_ranges({"T": 2.0, "Ts": 10000.0})
        self.assertEqual(r, {"long": (5e-4, 0.01), "middle": (0.01, 0.05),
                             "short": (0.05, 0.25), "whole": (5e-4, 0.25)})
        # at T = 80 the whole range ends below 0.01: the long times end with it
        r = points.fit_ranges({"T": 80.0, "Ts": 40000.0})
        self.assertEqual(r["long"], (1.25e-4, 1 / 160))
        self.assertEqual(r["whole"], (1.25e-4, 1 / 160))

    def test_slope_over_reads_the_analysis_part_fits_with_the_error_rule(self):
        s = summary(-1.2, 0.1, 10)
        s["spectrum"]["x_top"]["long_times"] = {"alpha": -1.0, "alpha_segment_sd": 0.2}
        s["spectrum"]["x_top"]["short_times"] = {"alpha": -0.5, "alpha_segment_sd": 0.4}
        s["spectrum"]["x_top"]["middle_times"] = None
        p = {"summary": s, "T": 2.0, "Ts": 10000.0}
        lo = points.slope_over(p, "long")
        self.assertEqual(lo[0], -1.0)
        self.assertAlmostEqual(lo[1], 0.2 / math.sqrt(10))
        self.assertEqual(lo[2], 9)
        self.assertAlmostEqual(points.slope_over(p, "short")[1], 0.4 / math.sqrt(10))
        self.assertEqual(points.slope_over(p, "whole"), points.alpha(p))
        self.assertIsNone(points.slope_over(p, "middle"))
        (a, _, _), (b, _, _) = points.parts_of(p)
        self.assertEqual((a, b), (-1.0, -0.5))
        self.assertIsNone(points.slope_over(p, "long", "K"))
        self.assertIsNone(points.parts_of(dict(p, summary=None)))


class CombinePart(unittest.TestCase):
    def test_combine_part_is_combine_runs_over_each_runs_part_fit(self):
        ps = []
        for a, sd in ((-1.0, 0.2), (-0.8, 0.3)):
            s = summary(-1.2, 0.1, 10, "K")
            s["spectrum"]["K"]["long_times"] = {"alpha": a, "alpha_segment_sd": sd}
            ps.append({"summary": s})
        ps.append({"summary": None})
        self.assertEqual(points.combine_part(ps, "long", "K"),
                         stats.combine_runs([(-1.0, 0.2, 10), (-0.8, 0.3, 10)]))
        self.assertEqual(points.combine_part(ps, "whole", "K"),
                         stats.combine_runs([(-1.2, 0.1, 10), (-1.2, 0.1, 10)]))
        self.assertEqual(points.combine_part(ps, "short", "K")[0], None)


class Tables(unittest.TestCase):
    def test_number_formats(self):
        self.assertEqual(tables.fmt_num(-1.23456), "-1.235")
        self.assertEqual(tables.fmt_num(2.5, 0), "2")
        self.assertEqual(tables.fmt_num(None), "n/a")
        self.assertEqual(tables.fmt_num(float("nan")), "n/a")
        self.assertEqual(tables.pm(-1.0, 0.0123), "-1.000 ± 0.012")
        self.assertEqual(tables.pm(-2.034, 0.1, 2), "-2.03 ± 0.10")
        self.assertEqual(tables.pm(-1.0, None), "-1.000")
        self.assertEqual(tables.pm(None, 0.1), "n/a")
        self.assertEqual(tables.pm(float("inf"), 0.1), "n/a")
        # errors to two significant digits, the value to the same place
        self.assertEqual(tables.pm_sig(0.06234, 0.003123), "0.0623 ± 0.0031")
        self.assertEqual(tables.pm_sig(30.16, 1.36), "30.2 ± 1.4")
        self.assertEqual(tables.pm_sig(1.125, 0.0429), "1.125 ± 0.043")
        self.assertEqual(tables.pm_sig(1245.0, 35.0), "1245 ± 35")
        self.assertEqual(tables.pm_sig(-1.0, 0.0), "-1.000 ± 0.000")
        self.assertEqual(tables.pm_sig(None, 0.1), "n/a")
        self.assertEqual(tables.pm(1.0, float("nan")), "1.000 ± n/a")

    def test_markdown_layout(self):
        self.assertEqual(tables.header(["a", "b c"]), ["| a | b c |", "|---|---|"])
        self.assertEqual(tables.row(["x", 3, "", "y", ""]), "| x | 3 | | y | |")
        lines = tables.claims_table([("s1", "engine 1"), ("s2", "engine 2")],
                                    [("claim", "-1", [("o1", "v1"), ("o2", "v2")])])
        self.assertEqual(lines, ["| claim | paper | engine 1 | verdict | engine 2 | verdict |",
                                 "|---|---|---|---|---|---|",
                                 "| claim | -1 | o1 | v1 | o2 | v2 |"])

    def test_alpha_rows_group_and_combine(self):
        def run(setup, T, H, alpha, sd, M=10, stderr=0.01):
            return dict(setup=setup, T=T, H=H, M=M, alpha=alpha, segment_sd=sd, stderr=stderr)
        runs = [run("a", 2.0, 20.0, -1.0, 0.05), run("a", 2.0, 20.0, -1.4, 0.05),
                run("a", 20.0, 20.0, -1.4, 0.1, stderr=0.03),
                run("a", 5.0, 40.0, -1.2, 0.1),          # alone at H = 40: left out
                run("b", 2.0, 20.0, None, 0.1),          # no alpha: left out
                run("c", 2.0, 20.0, -0.9, 0.2, M=4), run("c", 20.0, 20.0, -1.3, 0.2, M=4)]
        other, rows = tables.rows(runs, "T")
        self.assertEqual(other, "H")
        self.assertEqual([(r["setup"], r["value"], r["runs"]) for r in rows],
                         [("a", 2.0, 2), ("a", 20.0, 1), ("c", 2.0, 1), ("c", 20.0, 1)])
        mean, err, _, run_sd, _ = stats.combine_runs([(-1.0, 0.05, 10), (-1.4, 0.05, 10)])
        self.assertEqual((rows[0]["alpha"], rows[0]["error"], rows[0]["run_sd"]),
                         (mean, err, run_sd))
        self.assertAlmostEqual(rows[0]["alpha"], -1.2)
        self.assertAlmostEqual(rows[1]["error"], 0.1 / math.sqrt(10))
        self.assertIsNone(rows[1]["run_sd"])
        self.assertAlmostEqual(rows[1]["stderr"], 0.03)
        self.assertAlmostEqual(rows[2]["error"], 0.1)


class Figures(unittest.TestCase):
    def test_write_data(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "x.dat")
            figures.write_data(path, [(2, -1.0, 0.1), (20, -1.43, 1 / 3)])
            with open(path) as f:
                self.assertEqual(f.read(), "2.0 -1.0 0.1\n20.0 -1.43 0.3333333333333333\n")


    def test_lsq_line_own_intercept(self):
        # p = 3 tau^-2 on the bins from 10 on, a bin below the fit range far off the line, a
        # scattered bin in it: the line is the fit's own (slope and intercept of the bins
        # tau >= 10), not pinned to a bin
        taus = [1.0, 10.0, 20.0, 40.0, 80.0]
        ps = [1.0] + [3.0 * t ** -2 for t in taus[1:]]
        ps[2] *= 2.0
        rows = [(t, 0, 0, 1, p) for t, p in zip(taus, ps)]
        xs = [math.log10(t) for t in taus[1:]]
        ys = [math.log10(p) for p in ps[1:]]
        slope, c = np.polyfit(xs, ys, 1)
        got = figures.lsq_line(rows, 10.0, slope)
        self.assertAlmostEqual(got[0], slope, places=12)
        self.assertAlmostEqual(got[1], c, places=12)
        self.assertEqual(got[2], 4)
        self.assertAlmostEqual(math.log10(got[3]), sum(xs) / 4, places=12)
        self.assertNotAlmostEqual(got[1], math.log10(3.0), places=2)  # the scatter moved it
        with self.assertRaises(ValueError):  # a summary whose D_lsq is not the table's
            figures.lsq_line(rows, 10.0, slope + 0.1)
        self.assertIsNone(figures.lsq_line(rows, 50.0, slope))  # one bin: no line
        self.assertIsNone(figures.lsq_line(rows, 10.0, None))

class Series(unittest.TestCase):
    """series.py: the claims' numbers from archived series, on made-up series."""

    def test_segments_count_from_the_first_sample(self):
        t = np.array([2001.0, 2500.0, 12000.0, 12001.0, 22000.0, 22001.0])
        self.assertEqual(series.segment_of(t, 2001.0, 10000.0, 2).tolist(), [0, 0, 0, 1, 1, -1])

    def test_mean_over_segments(self):
        m, e, dof = series.mean_over_segments([1.0, 2.0, 3.0, 4.0])
        self.assertAlmostEqual(m, 2.5)
        self.assertAlmostEqual(e, math.sqrt(5.0 / 3.0) / 2.0)  # SD 1.29, / sqrt(4)
        self.assertEqual(dof, 3)
        self.assertEqual(series.mean_over_segments([1.0, math.nan]), (1.0, None, 0))

    def test_both_slopes_independent_and_exclusive(self):
        # 2 segments of 400 samples. Independent: the left slope active in the first half of
        # each segment, the right one on every other sample: both 1/4 = 1/2 x 1/2, ratio 1.
        n = 400
        seg = np.repeat([0, 1], n)
        left = np.tile(np.r_[np.full(n // 2, 3.0), np.zeros(n // 2)], 2)
        right = np.tile([3.0, 0.0], n)
        b = series.both_slopes(left, right, seg, 2, thresholds=(1.0,))[1.0]
        self.assertAlmostEqual(b["left"][0], 0.5)
        self.assertAlmostEqual(b["both"][0], 0.25)
        self.assertAlmostEqual(b["ratio"][0], 1.0)
        self.assertAlmostEqual(b["ratio"][1], 0.0)
        # Exclusive: the right slope active exactly where the left is not: never both
        b = series.both_slopes(left, 3.0 - left, seg, 2, thresholds=(1.0, 5.0))
        self.assertEqual(b[1.0]["both"][0], 0.0)
        self.assertEqual(b[1.0]["ratio"][0], 0.0)
        # above every value: no slope active, no ratio
        self.assertIsNone(b[5.0]["ratio"][0])

    def test_k_at_the_top_times(self):
        # energies every 0.1 from 0.1, the top every 1 from 1: K = +1 where K_l < K_r, else -1
        t_e = np.round(np.arange(1, 31) * 0.1, 10)
        K_l = np.where(np.arange(30) % 20 < 10, 0.0, 2.0)  # left quiet on t in 0.1..1.0, 2.1..3.0
        K_r = np.ones(30)
        K_l[9] = 1.0  # t = 1.0: a tie, K = -1 (K_l >= K_r)
        k = series.k_at(np.array([1.0, 2.0, 3.0, 3.05, 0.5]), t_e, K_l, K_r)
        self.assertEqual(k[:3].tolist(), [-1.0, -1.0, 1.0])
        self.assertEqual(k[4], 1.0)  # t = 0.5: K_l quiet
        self.assertTrue(math.isnan(k[3]))  # no energy sample at t = 3.05

    def test_k_following_minus_x_top_correlates_at_minus_one(self):
        rng = np.random.default_rng(3)
        x = rng.normal(size=2000)
        seg = np.repeat([0, 1, 2, 3], 500)
        r, e, dof = series.k_xtop_correlation(x, np.where(x > 0, -1.0, 1.0), seg, 4)
        self.assertLess(r, -0.7)  # -sign(x) against x: sqrt(2 / pi) = 0.80 for a normal x
        self.assertAlmostEqual(r, -math.sqrt(2 / math.pi), delta=0.05)
        self.assertEqual(dof, 3)
        r, _, _ = series.k_xtop_correlation(x, np.where(rng.normal(size=2000) > 0, -1.0, 1.0),
                                            seg, 4)
        self.assertLess(abs(r), 0.1)  # an independent K

    def test_median_filter_is_the_analysis_filter(self):
        # the analysis's loop (binary_series.cpp), written out: window i - W/2 .. i + (W-1)/2
        # cut to the series, a tie keeps the previous filtered value
        def loop(k, width):
            out, n = [], len(k)
            for i in range(n):
                v = sum(k[max(0, i - width // 2):min(n, i + (width - 1) // 2 + 1)])
                out.append(1.0 if v > 0 else -1.0 if v < 0 else (k[0] if i == 0 else out[-1]))
            return out
        rng = np.random.default_rng(5)
        for width in (1, 2, 4, 5, 60):
            k = np.where(rng.random(500) < 0.5, 1.0, -1.0)
            self.assertEqual(series.median_filter(k, width).tolist(), loop(list(k), width))
        # a tie at the start keeps k[0]
        self.assertEqual(series.median_filter(np.array([-1.0, 1.0, 1.0]), 2).tolist(),
                         [-1.0, -1.0, 1.0])

    def test_waiting_times_between_switchings(self):
        k = np.array([1, 1, -1, -1, -1, 1, 1, 1, 1, -1, -1])
        # switchings at samples 2, 5, 9: intervals 3 and 4 (the edges are no interval)
        self.assertEqual(series.waiting_times(k, 0.1).tolist(), [0.30000000000000004, 0.4])
        self.assertEqual(len(series.waiting_times(np.ones(5), 1.0)), 0)

    def test_segment_alphas_recover_each_segments_exponent(self):
        # segments built from sines at every bin frequency with amplitude f^(alpha/2): each
        # segment's periodogram is f^alpha exactly, so its fit is alpha
        N, rng = 1000, np.random.default_rng(7)
        j = np.arange(1, N // 2)
        n = np.arange(N)

        def segment(alpha):
            amp = (j / N) ** (alpha / 2)
            phase = rng.uniform(0, 2 * math.pi, len(j))
            return (amp[:, None] * np.cos(2 * math.pi * np.outer(j, n) / N + phase[:, None])
                    ).sum(axis=0)
        x = np.concatenate([segment(-1.0), segment(-2.0), segment(-1.5)])
        avg, each = series.segment_alphas(x, 3, N, 1.0, 0.005, 0.25)
        for got, want in zip(each, (-1.0, -2.0, -1.5)):
            self.assertAlmostEqual(got, want, places=6)
        self.assertNotAlmostEqual(avg, -1.5, places=2)  # the average's fit is another number
        self.assertTrue(-2.0 < avg < -1.0)
        m, e, dof = series.segment_fit_mean(
            {"x_top": x}, {"segments": 3, "samples_per_segment": N, "sample_interval": 1.0,
                           "fit_fmin": 0.005, "fit_fmax": 0.25, "alpha": avg})
        self.assertAlmostEqual(m, -1.5, places=6)
        self.assertAlmostEqual(e, 0.5 / math.sqrt(3), places=6)  # SD 0.5 of -1, -2, -1.5
        self.assertEqual(dof, 2)
        with self.assertRaises(ValueError):  # a summary that is not this archive's
            series.segment_fit_mean({"x_top": x}, {"segments": 3, "samples_per_segment": N,
                                                   "sample_interval": 1.0, "fit_fmin": 0.005,
                                                   "fit_fmax": 0.25, "alpha": avg + 0.01})

    def test_side_stays(self):
        x = np.array([1.0, 2.0, -1.0, -1.0, -1.0, 3.0, 0.0, 0.0, 1.0, 1.0])
        t = np.arange(10.0) + 100.0
        seg = np.array([0] * 10)
        (d, start), = series.side_stays(x, t, seg, 1)
        # changes of side at 102 (to <= 0), 105 (> 0), 106 (0 counts as <= 0), 108: stays 3, 1, 2
        self.assertEqual(d.tolist(), [3.0, 1.0, 2.0])
        self.assertEqual(start.tolist(), [102.0, 105.0, 106.0])
        # each segment on its own: no stay across the boundary
        (d0, _), (d1, _) = series.side_stays(x, t, np.array([0] * 5 + [1] * 5), 2)
        self.assertEqual((d0.tolist(), d1.tolist()), ([], [2.0]))  # 106..108 only

    def test_point_series_reads_both_kinds_of_archive(self):
        with tempfile.TemporaryDirectory() as d:
            pid = "dem_x/T2_H20_s1_M2"
            a = os.path.join(d, pid, "archive")
            os.makedirs(a)
            t_top = np.arange(2001.0, 2021.0)  # 20 samples: 2 segments of 10
            with h5py.File(os.path.join(a, "run.top.h5"), "w") as h5:
                h5["time"] = t_top
                h5["x_top"] = np.where(t_top < 2011, -1.0, 1.0).astype(np.float32)
            t_e = np.round(np.arange(20001, 20201) * 0.1, 10)
            with h5py.File(os.path.join(a, "run.energy.h5"), "w") as h5:
                h5["time"] = t_e
                h5["K_l"] = np.where(t_e < 2011, 0.0, 1.0).astype(np.float32)
                h5["K_r"] = np.full(len(t_e), 0.5, dtype=np.float32)
            s = series.point_series(d, {"pid": pid, "M": 2}, 10.0)
            self.assertEqual(s["top_segment"].tolist(), [0] * 10 + [1] * 10)
            self.assertEqual(s["K"].tolist(), [1.0] * 10 + [-1.0] * 10)
            self.assertEqual(len(s["K_l"]), 200)
            self.assertEqual(len(s["K_energy"]), 200)  # K(t) at the energies' own times
            self.assertEqual(s["K_energy"][0], 1.0)
            self.assertEqual(s["K_energy"][-1], -1.0)
            k_pid = "dem_x/T2_H20_s2_M2"  # a point whose archive keeps K(t) alone
            k_dir = os.path.join(d, k_pid, "archive")
            os.makedirs(k_dir)
            shutil.copy(os.path.join(a, "run.top.h5"), k_dir)
            with h5py.File(os.path.join(k_dir, "run.energy.h5"), "w") as h5:
                h5["time"] = t_e
                h5["K"] = np.where(t_e < 2011, 1, -1).astype(np.int8)
            s = series.point_series(d, {"pid": k_pid, "M": 2}, 10.0)
            self.assertIsNone(s["K_l"])
            self.assertEqual(s["K"].tolist(), [1.0] * 10 + [-1.0] * 10)
            self.assertIsNone(series.point_series(d, {"pid": "dem_x/none", "M": 2}, 10.0))

    def test_a_series_reads_as_its_text_from_a_text_file_and_from_an_archive(self):
        with tempfile.TemporaryDirectory() as d:
            txt = os.path.join(d, "run.energy.txt")
            with open(txt, "w") as f:
                f.write("# series: energy\n# series_archive_precision_until: 12.5\n"
                        "# time K_l K_r\n0.100 0 1.5e-07\n\n0.200 0.25 3\n")
            params, names, rows = series.read_series_text(txt)
            self.assertEqual(params, ["# series: energy\n",
                                      "# series_archive_precision_until: 12.5\n"])
            self.assertEqual(names, "# time K_l K_r\n")
            self.assertEqual(rows, [(0.1, "0.100 0 1.5e-07\n"), (0.2, "0.200 0.25 3\n")])
            self.assertEqual(series.text_parameters(txt),
                             {"series": "energy", "series_archive_precision_until": "12.5"})
            h5 = os.path.join(d, "run.top.h5")
            with h5py.File(h5, "w") as f:
                f.attrs["columns"] = "time x_top n_pile"
                f.attrs["series"] = "top"
                f["time"] = np.array([1.0, 2.25])
                f["x_top"] = np.array([0.1, -3.0], dtype=np.float32)
                f["n_pile"] = np.array([7, 8], dtype=np.int32)
            params, names, rows = series.read_series_text(h5)
            self.assertEqual((params, names), (["# series: top\n"], "# time x_top n_pile\n"))
            # the time as LAMMPS prints it, integers as integers, the float32 0.1 exact
            self.assertEqual(rows, [(1.0, "1.000 0.10000000149011612 7\n"),
                                    (2.25, "2.250 -3.0 8\n")])
            bad = os.path.join(d, "bad.txt")
            with open(bad, "w") as f:
                f.write("0.1 2\n")
            self.assertRaises(SystemExit, series.read_series_text, bad)


class FiniteSize(unittest.TestCase):
    """The fits of alpha(w) (stats.weighted_line, stats.limit_fit) and the rule of part D
    (finite_size.fit_forms) on points made from known forms."""

    def test_weighted_line_matches_numpy_and_its_covariance(self):
        xs, ys, es = [1.0, 2.0, 3.0, 5.0], [1.1, 2.9, 5.2, 8.8], [0.1, 0.2, 0.1, 0.3]
        a, b, ea, eb, chi2, dof = stats.weighted_line(xs, ys, es)
        coef, cov = np.polyfit(xs, ys, 1, w=[1 / e for e in es], cov="unscaled")
        self.assertAlmostEqual(b, coef[0], places=12)
        self.assertAlmostEqual(a, coef[1], places=12)
        self.assertAlmostEqual(eb, math.sqrt(cov[0][0]), places=12)
        self.assertAlmostEqual(ea, math.sqrt(cov[1][1]), places=12)
        res = sum(((y - a - b * x) / e) ** 2 for x, y, e in zip(xs, ys, es))
        self.assertAlmostEqual(chi2, res, places=12)
        self.assertEqual(dof, 2)
        with self.assertRaises(ValueError):
            stats.weighted_line([2.0, 2.0], [1.0, 3.0], [0.1, 0.1])

    def test_limit_fit_recovers_a_known_limit_and_its_profile_interval(self):
        ws = [40, 80, 160, 240, 320]
        ys = [-1.5 + 2.0 * w ** -0.7 for w in ws]
        f = stats.limit_fit(ws, ys, [0.01] * 5)
        self.assertAlmostEqual(f["theta"], 0.70, places=6)
        self.assertAlmostEqual(f["y_inf"], -1.5, places=9)
        self.assertAlmostEqual(f["c"], 2.0, places=6)
        self.assertEqual(f["dof"], 2)
        lo, hi = f["interval"]
        self.assertLess(lo, -1.5)
        self.assertGreater(hi, -1.5)
        # at the interval's ends the profile's chi2 is 1 above the minimum (0 here): check one
        # end by minimising over theta and c with y_inf held there
        best = min(sum(((y - lo - c * w ** -th) / 0.01) ** 2 for w, y in zip(ws, ys))
                   for th in [0.02 + 0.01 * k for k in range(399)]
                   for c in [sum((y - lo) * w ** -th for w, y in zip(ws, ys))
                             / sum(w ** (-2 * th) for w in ws)])
        self.assertAlmostEqual(best, 1.0, delta=0.02)

    def test_limit_fit_leaves_a_logarithm_unbounded(self):
        ws = [40, 80, 160, 240, 320]
        ys = [-0.84 - 0.14 * math.log(w / 40) for w in ws]
        f = stats.limit_fit(ws, ys, [0.01] * 5)
        self.assertIsNone(f["interval"])
        self.assertLess(f["theta"], 0.05)

    def test_the_rule_tells_a_limit_from_a_logarithm(self):
        import finite_size
        ws = [40, 80, 160, 240, 320]
        log_rows = [(w, -0.84 - 0.14 * math.log(w / 40), 0.005, 3) for w in ws]
        f = finite_size.fit_forms(log_rows)
        self.assertEqual(f["verdict"], "steepens without a limit over these widths")
        self.assertTrue(f["last_step"][3].startswith("resolved: negative"))
        lim_rows = [(w, -1.2 + 12.0 / w, 0.01, 3) for w in ws]
        f = finite_size.fit_forms(lim_rows)
        self.assertEqual(f["verdict"], "converges")
        self.assertAlmostEqual(f["inverse"][0], -1.2, places=9)
        # three widths with errors large enough for both forms: inconclusive, and why
        f = finite_size.fit_forms([(w, -0.84 - 0.14 * math.log(w / 40), 0.2, 3)
                                   for w in ws[:3]])
        self.assertEqual(f["verdict"], "inconclusive")
        self.assertIn("both", f["why"])
        self.assertEqual(finite_size.fit_forms(log_rows[:2])["verdict"], "inconclusive")


class Claims(unittest.TestCase):
    """claims.py: the counting of the verdicts, and the width points it reads."""

    def test_verdicts_of_a_cell(self):
        self.assertEqual(len(claims.verdicts_of("agrees (0.3 σ, 95 % interval ±0.34)")), 1)
        self.assertEqual(len(claims.verdicts_of("agrees: K(t) follows -x_top(t); its fall "
                                                "with T is not resolved (T = 80: r = 0.11)")), 1)
        self.assertEqual(len(claims.verdicts_of("whole range: differs (+0.17); long times: "
                                                "agrees (0.5 σ)")), 2)
        self.assertEqual(len(claims.verdicts_of("agrees at T = 2 (...); not resolved at "
                                                "T = 20")), 2)
        self.assertEqual(claims.verdicts_of("see there"), [])
        self.assertEqual(claims.verdicts_of("—"), [])

    def test_width_points(self):
        with tempfile.TemporaryDirectory() as d:
            for setup, point in (("dem_a", "T2_H20_s1_M4"), ("dem_a_w40", "T2_H20_s1_M4"),
                                 ("dem_a_w40", "T2_H20_s1_M10"), ("dem_a_w40", "T5_H20_s2_M4"),
                                 ("dem_ab", "T2_H20_s1_M4")):
                os.makedirs(os.path.join(d, setup, point))
                with open(os.path.join(d, setup, point, "summary.json"), "w") as f:
                    f.write("{}")
            os.makedirs(os.path.join(d, "dem_a_w160"))  # planned: a pile, no point yet
            runs, planned = points.width_points(d, "dem_a", 4)
            self.assertEqual([(p["floor"], p["T"], p["pid"]) for p in runs],
                             [(40, 2.0, "dem_a_w40/T2_H20_s1_M4"),
                              (80, 2.0, "dem_a/T2_H20_s1_M4")])
            self.assertTrue(planned)
            self.assertEqual(points.width_points(d, "dem_ab", 4)[1], False)


if __name__ == "__main__":
    unittest.main()
