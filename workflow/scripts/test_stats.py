"""Tests of stats.py on made-up inputs with known answers (run by ctest through pytest or
python3 -m unittest)."""

import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import stats  # noqa: E402


class Stats(unittest.TestCase):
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

    def test_consistent(self):
        self.assertTrue(stats.consistent(3.0, 3))
        self.assertFalse(stats.consistent(30.0, 3))
        self.assertFalse(stats.consistent(0.0, 0))


if __name__ == "__main__":
    unittest.main()
