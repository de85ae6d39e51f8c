#!/usr/bin/env python3
"""Independent check of the position limits: no clearly shorter motion inside, no wrong error.

Draws seeded 1-DOF problems as the oracle's "random" category does (p0, pf ~ N(0, 4^2), ...),
plans each without position limits (steady-otg batch), and sets min_position/max_position
so that they cut into that motion's range: between the extreme every motion passes (the
fastest turn, forwards from the start and backwards from the target) and the range. The
problems are planned again with the limits, and each answer is checked by a linear program
written apart from the generator (jerk constant on N equal steps, |j| <= j_max, acceleration,
velocity and position bounds at the step ends, the target state at the end):

  * a trajectory of duration T: the LP is solved at --durations durations from the
    unconstrained optimum T0 (no motion inside is shorter) up to (1 - --gap) T; where it has a
    solution that also holds under exact integration (below), a clearly shorter motion inside
    exists: the check fails. A solution that passes a limit between the step ends (by O(dt^2 a))
    and fits no more once the bounds are shrunk by that excess is solved again with 4x the
    steps: no solution then, it is counted as gone; else reported as SUSPECT, counted, and it
    does not fail;
  * an error: the LP is solved at 1, 1.25, 1.6, 2, 3 and 5 times T0; where it has a solution
    whose exact integration (the extrema of every segment) stays inside and ends at the target
    (the position bounds shrunk by the excess between the step ends, up to three rounds), a
    motion inside exists and the error is wrong: the check fails.

  poslim_lp_check.py --otg build/apps/steady-otg/steady-otg --count 20 --seed 1

A start outside the limits (its velocity must pass its bound: a brake) is not inside the LP's
bounds: the LP then starts where the fastest brake into the limits ends (jerk against the
excess, the acceleration bound held), so it finds only motions that begin with that brake.

Needs numpy and scipy (Debian: python3-scipy). Exit status 0 when no check fails.
"""
import argparse
import json
import math
import random
import subprocess
import sys

import numpy as np
from scipy.optimize import linprog


def run(otg, cases):
    inp = "".join(json.dumps(c) + "\n" for c in cases)
    out = subprocess.run([otg, "batch"], input=inp, capture_output=True, text=True, check=True)
    return [json.loads(line) for line in out.stdout.splitlines() if line.strip()]


def position_range(c, segments):
    """Exact extrema of the segments (end points and the roots of v(t) inside each)."""
    p, v, a = c["current_position"][0], c["current_velocity"][0], c["current_acceleration"][0]
    lo = hi = p
    for dt, j in segments:
        roots = []
        if j != 0.0:
            disc = a * a - 2.0 * j * v
            if disc >= 0.0:
                r = math.sqrt(disc)
                roots = [(-a - r) / j, (-a + r) / j]
        elif a != 0.0:
            roots = [-v / a]
        for s in roots + [dt]:
            if 0.0 < s <= dt:
                q = p + v * s + a * s * s / 2 + j * s ** 3 / 6
                lo, hi = min(lo, q), max(hi, q)
        p, v, a = p + v * dt + a * dt * dt / 2 + j * dt ** 3 / 6, v + a * dt + j * dt * dt / 2, a + j * dt
    return lo, hi


def forced_peak(p, v, a, a_min, j):
    """Peak of the integral of max(a - j t, a_min): every motion from (p, v, a) passes it."""
    t1 = (a - a_min) / j
    disc = a * a + 2 * j * v
    if disc < 0:
        return p
    t = (a + math.sqrt(disc)) / j
    if t <= 0:
        return p
    if t <= t1:
        return p + v * t + a * t * t / 2 - j * t ** 3 / 6
    p1, v1 = p + v * t1 + a * t1 * t1 / 2 - j * t1 ** 3 / 6, v + a * t1 - j * t1 * t1 / 2
    t2 = -v1 / a_min
    return max(p, p1 + v1 * t2 + a_min * t2 * t2 / 2)


def draw(r):
    g = r.gauss
    vf = g(0, 0.8) if r.random() < 0.7 else 0.0
    af = g(0, 0.8) if r.random() < 0.6 else 0.0
    vmax, amax, jmax = r.uniform(0.08, 16) + abs(vf), r.uniform(0.08, 16) + abs(af), r.uniform(0.08, 16)
    p0, pf = g(0, 4), g(0, 4)
    v0 = g(0, 0.8) if r.random() < 0.9 else 0.0
    a0 = g(0, 0.8) if r.random() < 0.8 else 0.0
    if (af < 0 and vf + af * af / (2 * jmax) > vmax) or (af > 0 and vf - af * af / (2 * jmax) < -vmax):
        return None
    if abs(v0) > vmax or abs(a0) > amax:
        return None
    return dict(current_position=[p0], current_velocity=[v0], current_acceleration=[a0],
                target_position=[pf], target_velocity=[vf], target_acceleration=[af],
                max_velocity=[vmax], max_acceleration=[amax], max_jerk=[jmax])


def brake_prefix(c):
    """The fastest way into the state from which the limits can be kept (as the checkers read a
    brake pre-profile: acceleration inside, no unavoidable velocity overshoot): jerk against the
    acceleration's excess. Returns (segments, state); no segments when the start is inside."""
    p, v, a = c["current_position"][0], c["current_velocity"][0], c["current_acceleration"][0]
    V, A, J = c["max_velocity"][0], c["max_acceleration"][0], c["max_jerk"][0]

    def inside(v, a):
        return abs(a) <= A * (1 + 1e-12) and abs(v + a * abs(a) / (2 * J)) <= V * (1 + 1e-12) and abs(v) <= V * (1 + 1e-12)

    if inside(v, a):
        return [], (p, v, a)
    # Direction: against the velocity's unavoidable excess (or the acceleration's); the jerk
    # until the acceleration reaches its bound that way, then that bound held.
    peak = v + a * abs(a) / (2 * J)
    sgn = -1.0 if (peak > V or v > V or a > A) else 1.0
    jerk = sgn * J
    t1 = max(0.0, (sgn * A - a) / jerk)  # until a = sgn * A

    def path(t):
        if t <= t1:
            return [(t, jerk)]
        return [(t1, jerk), (t - t1, 0.0)]

    def state(t):
        q = (p, v, a)
        for dt, j in path(t):
            q = integrate(*q, j, dt)
        return q

    lo, hi = 0.0, 1.0
    while not inside(*state(hi)[1:]):
        hi *= 2
        if hi > 1e6:
            return None, None
    for _ in range(100):
        mid = (lo + hi) / 2
        if inside(*state(mid)[1:]):
            hi = mid
        else:
            lo = mid
    return [seg for seg in path(hi) if seg[0] > 0], state(hi)


def integrate(p, v, a, j, t):
    return p + v * t + a * t * t / 2 + j * t ** 3 / 6, v + a * t + j * t * t / 2, a + j * t


def lp_motion(c, T, N, shrink=0.0):
    """With a start outside the limits (a brake): brake_prefix, then the LP below from its end
    for the rest of T (the prefix's segments first)."""
    prefix, state = brake_prefix(c)
    if prefix is None:
        return None
    if prefix:
        t_b = sum(dt for dt, _ in prefix)
        if t_b >= T:
            return None
        rest = dict(c, current_position=[state[0]], current_velocity=[state[1]],
                    current_acceleration=[state[2]])
        if min(state[0], c["min_position"][0]) < c["min_position"][0] or state[0] > c["max_position"][0]:
            return None
        tail = lp_motion_inside(rest, T - t_b, N, shrink)
        return None if tail is None else prefix + tail
    return lp_motion_inside(c, T, N, shrink)


def lp_motion_inside(c, T, N, shrink=0.0):
    """A jerk sequence on N equal steps of a motion of duration T from the current state to the
    target (|j| <= j_max; acceleration, velocity and, shrunk by `shrink` on both sides,
    position bounds at the step ends), or None when the linear program has none."""
    p0, v0, a0 = c["current_position"][0], c["current_velocity"][0], c["current_acceleration"][0]
    pf, vf, af = c["target_position"][0], c["target_velocity"][0], c["target_acceleration"][0]
    V, A, J = c["max_velocity"][0], c["max_acceleration"][0], c["max_jerk"][0]
    lo, hi = c["min_position"][0] + shrink, c["max_position"][0] - shrink
    if lo > hi:
        return None
    dt = T / N
    k = np.arange(1, N + 1)[:, None]  # node index
    i = np.arange(N)[None, :]         # step index
    L = np.clip(k - i, 0, 1) * dt     # how long step i acts before node k (dt or 0)
    rem = np.clip((k - i - 1) * dt, 0, None)  # time from the step's end to node k
    Ma = L
    Mv = L * L / 2 + L * rem
    Mp = L ** 3 / 6 + L * L / 2 * rem + L * rem * rem / 2
    t = k[:, 0] * dt
    ba, bv, bp = a0 + 0 * t, v0 + a0 * t, p0 + v0 * t + a0 * t * t / 2
    rows, rhs = [Ma, -Ma, Mv, -Mv], [A - ba, A + ba, V - bv, V + bv]
    big = 1e12
    if hi < big:
        rows.append(Mp)
        rhs.append(hi - bp)
    if lo > -big:
        rows.append(-Mp)
        rhs.append(-lo + bp)
    A_ub, b_ub = np.vstack(rows), np.concatenate(rhs)
    A_eq = np.vstack([Ma[-1], Mv[-1], Mp[-1]])
    b_eq = np.array([af - ba[-1], vf - bv[-1], pf - bp[-1]])
    res = linprog(np.zeros(N), A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=b_eq,
                  bounds=[(-J, J)] * N, method="highs")
    return [(dt, float(j)) for j in res.x] if res.status == 0 else None


def lp_feasible(c, T, N):
    return lp_motion(c, T, N) is not None


def verified_motion(c, T, N):
    """A motion of duration T that stays inside the limits exactly (the extrema of every
    segment, within 1e-9 of the scale) and ends at the target (1e-7): the LP's, with the
    position bounds shrunk by the excess between the step ends until it fits (three rounds);
    None when there is none."""
    lo_lim, hi_lim = c["min_position"][0], c["max_position"][0]
    scale = max(1.0, abs(c["current_position"][0]), abs(c["target_position"][0]))
    tol = 1e-9 * scale
    shrink = 0.0
    for _ in range(3):
        segs = lp_motion(c, T, N, shrink)
        if segs is None:
            return None
        lo, hi = position_range(c, segs)
        p, v, a = c["current_position"][0], c["current_velocity"][0], c["current_acceleration"][0]
        for dt, j in segs:
            p, v, a = p + v * dt + a * dt * dt / 2 + j * dt ** 3 / 6, v + a * dt + j * dt * dt / 2, a + j * dt
        end_ok = (abs(p - c["target_position"][0]) <= 1e-7 * scale and abs(v - c["target_velocity"][0]) <= 1e-7 * scale
                  and abs(a - c["target_acceleration"][0]) <= 1e-7 * scale)
        excess = max(hi - hi_lim, lo_lim - lo)
        if excess <= tol and end_ok:
            return segs
        if not end_ok:
            return None
        shrink += 2.0 * excess
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--otg", required=True)
    ap.add_argument("--count", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--steps", type=int, default=240)
    ap.add_argument("--durations", type=int, default=8, help="durations scanned below each answer")
    ap.add_argument("--gap", type=float, default=0.005, help="relative gap left below each answer")
    args = ap.parse_args()
    r = random.Random(args.seed)
    cases = []
    while len(cases) < args.count:
        base = [c for c in (draw(r) for _ in range(200)) if c]
        for c, o in zip(base, run(args.otg, base)):
            if o["result"] != "ok" or len(cases) >= args.count:
                continue
            lo, hi = position_range(c, o["dofs"][0]["segments"])
            p0, v0, a0 = c["current_position"][0], c["current_velocity"][0], c["current_acceleration"][0]
            pf, vf, af = c["target_position"][0], c["target_velocity"][0], c["target_acceleration"][0]
            A, J = c["max_acceleration"][0], c["max_jerk"][0]
            need_hi = max(p0, pf, forced_peak(p0, v0, a0, min(-A, a0), J), forced_peak(pf, -vf, af, min(-A, af), J))
            need_lo = min(p0, pf, -forced_peak(-p0, -v0, -a0, min(-A, -a0), J),
                          -forced_peak(-pf, vf, -af, min(-A, -af), J))
            cut_hi, cut_lo = hi - need_hi > 1e-3, need_lo - lo > 1e-3
            if not (cut_hi or cut_lo):
                continue
            c["max_position"] = [need_hi + r.random() * (hi - need_hi) if cut_hi else hi + r.random()]
            c["min_position"] = [need_lo - r.random() * (need_lo - lo) if cut_lo else lo - r.random()]
            c["id"] = f"lp-{args.seed}-{len(cases)}"
            c["unconstrained_duration"] = o["duration"]
            cases.append(c)
    failed = ok = errors = lps = suspect = resolved = 0
    for c, o in zip(cases, run(args.otg, cases)):
        T0 = c["unconstrained_duration"]
        if o["result"] != "ok":
            # An error claims that no motion inside exists: a motion inside that the LP finds
            # and the exact check confirms, of any of these durations, refutes it.
            errors += 1
            for f in (1.0, 1.25, 1.6, 2.0, 3.0, 5.0):
                lps += 1
                if verified_motion(c, f * T0, args.steps):
                    failed += 1
                    print(f"WRONG ERROR: a motion inside of {f * T0} s exists ({o.get('message')}):", json.dumps(c))
                    break
            continue
        ok += 1
        T = o["duration"]
        lo, hi = position_range(c, o["dofs"][0]["segments"])
        tol = 1e-8 * max(1.0, abs(lo), abs(hi))
        if hi > c["max_position"][0] + tol or lo < c["min_position"][0] - tol:
            failed += 1
            print("OUTSIDE", json.dumps(c))
        # No shorter motion inside: a dense scan of durations from the unconstrained optimum
        # (no motion inside is shorter) to (1 - gap) T, each decided by the LP on its own.
        if T * (1 - args.gap) > T0:
            n = args.durations
            for m in range(n):
                tau = T0 + (T * (1 - args.gap) - T0) * m / max(1, n - 1)
                lps += 1
                if lp_feasible(c, tau, args.steps):
                    fine = 4 * args.steps
                    coarse_ok = verified_motion(c, tau, args.steps) is not None
                    if not coarse_ok and not lp_feasible(c, tau, fine):
                        resolved += 1  # with 4x the steps the LP has no solution there
                        continue
                    if coarse_ok or verified_motion(c, tau, fine):
                        failed += 1
                        print(f"SHORTER: a motion inside of {tau} s exists (the LP's, exactly "
                              f"integrated), steady-otg {T} s:", json.dumps(c))
                    else:
                        # Only with the LP's relaxation between the step ends (the position
                        # passes a limit there): not a motion inside.
                        suspect += 1
                        print(f"SUSPECT: the LP finds {tau} s only by passing a limit between "
                              f"its steps, steady-otg {T} s:", json.dumps(c))
                    break
    print(f"poslim_lp_check: {len(cases)} cases, {ok} planned, {errors} errors, {lps} LPs "
          f"({args.steps} steps), {resolved} shorter ones gone with {4 * args.steps} steps, "
          f"{suspect} shorter only in the LP's relaxation, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
