#!/usr/bin/env python3
"""How closely a smooth curve can follow the thesis's timing tables, and what its slopes say.

For each table (turn, arc, straight) a polynomial in the duration is fitted under the cost that
`otslam fit-motion` minimises (each row's error over its bar tolerance, squared, plus a steep
penalty beyond 0.8 of the tolerance; iteratively reweighted least squares). It prints each row's
error in tolerances, the cost, and the curve's slope (what one more second adds) along the
durations. A robot running under the same conditions every time cannot have a slope that falls
once it is up to speed (docs/motion-model.md, "What the rows themselves say").
Usage: bench/thesis_tables_curves.py [DEGREE ...]   (default 2 3 4)
"""
import pathlib
import sys

TABLES = pathlib.Path(__file__).resolve().parent.parent / "core/motion/data/thesis_motion_tables.csv"


def read_tables():
    tables = {}
    for line in TABLES.read_text().splitlines():
        cells = line.split(",")
        if line.startswith("#") or cells[0] == "table" or len(cells) != 6:
            continue
        kind, t = cells[0], float(cells[1])
        mean, sd = (float(cells[4]), float(cells[5])) if kind == "straight" else (
            float(cells[2]), float(cells[3]))
        tolerance = max(sd, 1.0 if kind == "straight" else 2.0)
        tables.setdefault(kind, []).append((t, mean, tolerance))
    return tables


def solve(a, b):
    n = len(b)
    m = [a[i][:] + [b[i]] for i in range(n)]
    for i in range(n):
        p = max(range(i, n), key=lambda r: abs(m[r][i]))
        m[i], m[p] = m[p], m[i]
        for r in range(n):
            if r != i:
                f = m[r][i] / m[i][i]
                for c in range(i, n + 1):
                    m[r][c] -= f * m[i][c]
    return [m[i][n] / m[i][i] for i in range(n)]


def weighted_fit(rows, degree, weights):
    n = degree + 1
    a = [[0.0] * n for _ in range(n)]
    b = [0.0] * n
    for (t, mean, tol), w in zip(rows, weights):
        phi = [t**j for j in range(n)]
        for i in range(n):
            b[i] += w * phi[i] * mean / tol**2
            for j in range(n):
                a[i][j] += w * phi[i] * phi[j] / tol**2
    return solve(a, b)


def fit(rows, degree):
    weights = [1.0] * len(rows)
    for _ in range(200):
        c = weighted_fit(rows, degree, weights)
        errors = [(sum(c[j] * t**j for j in range(degree + 1)) - m) / tol for t, m, tol in rows]
        weights = [w * (1 + 20 * max(0.0, abs(e) - 0.8) ** 2) for w, e in zip(weights, errors)]
        total = sum(weights)
        weights = [w * len(weights) / total for w in weights]
    cost = sum(e * e + 20 * max(0.0, abs(e) - 0.8) ** 2 for e in errors)
    return c, errors, cost


def main():
    degrees = [int(d) for d in sys.argv[1:]] or [2, 3, 4]
    tables = read_tables()
    for degree in degrees:
        total = 0.0
        print(f"degree {degree}")
        for kind, rows in tables.items():
            c, errors, cost = fit(rows, degree)
            total += cost
            slope = [sum(j * c[j] * t ** (j - 1) for j in range(1, degree + 1)) for t, _, _ in rows]
            unit = "cm/s" if kind == "straight" else "deg/s"
            print(f"  {kind:8s} cost {cost:6.2f}, worst {max(map(abs, errors)):.2f} tolerances; "
                  f"errors {' '.join(f'{e:+.2f}' for e in errors)}")
            print(f"  {'':8s} slope ({unit}) at 0.1..1.0 s: {' '.join(f'{s:.0f}' for s in slope)}")
        print(f"  total cost {total:.2f} over 30 rows")


if __name__ == "__main__":
    main()
