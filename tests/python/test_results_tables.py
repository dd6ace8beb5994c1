"""docs/results.md's seed tables: mean ± spread per variant, and a module effect called real only
beyond the seed noise."""

import csv
import os
import tempfile
import unittest

from graphworld.seed_table import read_rows, table

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")

COLUMNS = ["method", "scenes", "frames", "l2_3s", "l2_avg", "col_3s", "col_avg", "col_moving_avg",
           "col_static_avg"]


def write_csv(rows):
    f = tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False, newline="")
    w = csv.writer(f)
    w.writerow(COLUMNS)
    for name, l2, col in rows:
        w.writerow([name, 10, 400, l2, l2, col, col, col, 0])
    f.close()
    return f.name


class SeedTable(unittest.TestCase):
    def test_means_spreads_and_verdicts(self):
        path = write_csv([("constant velocity", 2.0, 3.0), ("GraphWorld", 1.0, 2.0),
                          ("full seed 8", 1.2, 2.2), ("no_ecig seed 7", 1.5, 2.1),
                          ("no_ecig seed 8", 1.7, 2.3), ("neither seed 7", 1.1, 2.0),
                          ("neither seed 8", 1.3, 2.4)])
        try:
            groups, baseline = read_rows(path, "full seed 7")
            text = table(groups, baseline, "T")
        finally:
            os.unlink(path)
        self.assertIn("| GraphWorld (full) | 7, 8 | 400 | 1.10 ± 0.10 | 2.10 ± 0.10 |", text)
        # ECIG: 1.6 - 1.1 = +0.50 against a noise of 0.1 + 0.1: real, it helps.
        self.assertIn("- ECIG: L2 avg (m) +0.50 (noise 0.20: helps)", text)
        # Col.: 2.2 - 2.1 = +0.10, noise 0.2: within noise.
        self.assertIn("Col. avg (%) +0.10 (noise 0.20: within seed noise)", text)
        self.assertIn("- both modules: L2 avg (m) +0.10 (noise 0.20: within seed noise)", text)
        self.assertIn("every full-model seed beats constant velocity (1.20 vs 2.00 at worst)", text)

    def test_a_row_that_is_not_a_seed_run_is_refused(self):
        path = write_csv([("GraphWorld", 1.0, 2.0), ("w/o ECIG", 1.0, 2.0)])
        try:
            with self.assertRaises(SystemExit) as e:
                read_rows(path, "full seed 7")
        finally:
            os.unlink(path)
        self.assertIn("row 'w/o ECIG' is not named 'VARIANT seed S'", str(e.exception))


if __name__ == "__main__":
    unittest.main()
