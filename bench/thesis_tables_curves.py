#!/usr/bin/env python3
"""How closely simple smooth curves follow the thesis's timing tables, one curve per table.

Each curve is fitted under the cost `otslam fit-motion` minimises (each row's error over its bar
tolerance, squared, plus a steep penalty beyond 0.8 of the tolerance): first a first-order
response, rate * (t - tau * (1 - exp(-t / tau))) + offset (Nelder-Mead), then polynomials in the
duration (iteratively reweighted least squares). It prints each row's error in tolerances and
the cost; a row within its tolerance meets the bar's mean test (docs/motion-model.md, "What the
rows themselves say").
Usage: bench/thesis_tables_curves.py [DEGREE ...]   (default 2 3)
"""
import math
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
    return c, errors, cost_of(errors)


def cost_of(errors):
    return sum(e * e + 20 * max(0.0, abs(e) - 0.8) ** 2 for e in errors)


def nelder_mead(f, x, step, iterations=3000):
    n = len(x)
    points = [x] + [[x[j] + (step if j == i else 0.0) for j in range(n)] for i in range(n)]
    values = [f(p) for p in points]
    for _ in range(iterations):
        order = sorted(range(n + 1), key=lambda i: values[i])
        points, values = [points[i] for i in order], [values[i] for i in order]
        centre = [sum(p[j] for p in points[:-1]) / n for j in range(n)]
        towards = lambda k: [centre[j] + k * (points[-1][j] - centre[j]) for j in range(n)]
        reflected = towards(-1.0)
        fr = f(reflected)
        if fr < values[0]:
            expanded = towards(-2.0)
            fe = f(expanded)
            points[-1], values[-1] = (expanded, fe) if fe < fr else (reflected, fr)
        elif fr < values[-2]:
            points[-1], values[-1] = reflected, fr
        else:
            contracted = towards(0.5)
            fc = f(contracted)
            if fc < values[-1]:
                points[-1], values[-1] = contracted, fc
            else:
                for i in range(1, n + 1):
                    points[i] = [points[0][j] + 0.5 * (points[i][j] - points[0][j]) for j in range(n)]
                    values[i] = f(points[i])
    best = min(range(n + 1), key=lambda i: values[i])
    return points[best], values[best]


def first_order(x, t):
    rate, tau = math.exp(x[0]), math.exp(x[1])
    return rate * (t - tau * (1 - math.exp(-t / tau))) + x[2]


def fit_first_order(rows):
    def cost(x):
        return cost_of([(first_order(x, t) - m) / tol for t, m, tol in rows])

    best = None
    for rate in (50.0, 150.0):
        for tau in (0.03, 0.1, 0.3):
            x, value = nelder_mead(cost, [math.log(rate), math.log(tau), 0.0], 0.3)
            x, value = nelder_mead(cost, x, 0.1)
            if best is None or value < best[1]:
                best = (x, value)
    x = best[0]
    return x, [(first_order(x, t) - m) / tol for t, m, tol in rows]


def print_errors(kind, errors):
    print(f"  {kind:8s} cost {cost_of(errors):6.2f}, worst {max(map(abs, errors)):.2f} tolerances; "
          f"errors {' '.join(f'{e:+.2f}' for e in errors)}")


def main():
    degrees = [int(d) for d in sys.argv[1:]] or [2, 3]
    tables = read_tables()
    print("first-order response")
    total = 0.0
    for kind, rows in tables.items():
        x, errors = fit_first_order(rows)
        total += cost_of(errors)
        print_errors(kind, errors)
        unit = "cm/s" if kind == "straight" else "deg/s"
        print(f"  {'':8s} rate {math.exp(x[0]):.1f} {unit}, tau {math.exp(x[1]):.3f} s, "
              f"offset {x[2]:+.2f}")
    print(f"  total cost {total:.2f} over 30 rows")
    for degree in degrees:
        total = 0.0
        print(f"degree {degree}")
        for kind, rows in tables.items():
            _, errors, cost = fit(rows, degree)
            total += cost
            print_errors(kind, errors)
        print(f"  total cost {total:.2f} over 30 rows")


if __name__ == "__main__":
    main()
