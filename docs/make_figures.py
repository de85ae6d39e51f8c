#!/usr/bin/python3
"""Figures of docs/otg.md, written to docs/figures/ (matplotlib, Agg backend).

    python3 docs/make_figures.py build/apps/steady-otg/steady-otg      (or `make figures`)

1. otg_profile.png: one DOF from a state outside its limits: the brake pre-profile, then the
   time-optimal profile to a moving target (jerk, acceleration, velocity, position), computed
   by `steady-otg batch`.
2. otg_feasible_durations.png: the feasible-duration view for one DOF that cruises at its target
   velocity: the band [P_lo(T), P_hi(T)] of final positions reachable at exactly T, the blocked
   interval it makes, and at one T the two extremal profiles and their blend. The band is
   computed here from the closed form of this example (v0 = vf, a0 = af = 0), and the minimum
   duration steady-otg reports for it is marked.
3. otg_synchronization.png: three DOFs without synchronization (each its own minimum) and with
   time synchronization (all arrive together), from `steady-otg batch`.
4. otg_second_order.png: one acceleration-limited DOF (max_jerk "inf") with a blocked interval
   (v0 = vf = 5, dp = 24, |a| <= 1: feasible [4, 8] and [12, inf)), planned by `steady-otg
   batch` at its minimum 4 s, at 8 s and, asked for at least 10 s, at 12 s: acceleration steps,
   velocity and position.
5. otg_position_limits.png: one DOF without and with position limits, side by side (position,
   a zoom at min_position, velocity): the time-optimal motion passes below min_position before
   it arrives from below; inside the limits the motion turns at the limit (v = 0 there) and
   arrives later. Bottom row: a velocity-interface DOF to v 0.5 without and with max_position 2
   (it would pass 2 after its end; it stops at 2 instead). From `steady-otg batch`.
"""
import json
import math
import os
import subprocess
import sys

os.environ.setdefault("MPLBACKEND", "Agg")
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "figures")


def integrate(p, v, a, j, t):
    return p + t * (v + t * (a / 2 + t * j / 6)), v + t * (a + t * j / 2), a + t * j


def sample(state, segments, n=400, t_end=None):
    """Samples (t, p, v, a, j) of a segment list from state, n points per unit of time."""
    total = sum(dt for dt, _ in segments)
    t_end = total if t_end is None else t_end
    ts, ps, vs, accs, js = [], [], [], [], []
    steps = max(200, int(n * t_end))
    for i in range(steps + 1):
        t = t_end * i / steps
        p, v, a = state
        rest, jerk = t, 0.0
        for dt, jerk in segments:
            if rest <= dt:
                break
            p, v, a = integrate(p, v, a, jerk, dt)
            rest -= dt
        else:
            jerk = 0.0
        p, v, a = integrate(p, v, a, jerk, rest)
        ts.append(t), ps.append(p), vs.append(v), accs.append(a), js.append(jerk)
    return ts, ps, vs, accs, js


def batch(steady_otg, problems):
    text = "".join(json.dumps(p) + "\n" for p in problems)
    out = subprocess.run([steady_otg, "batch"], input=text, capture_output=True, text=True, check=True)
    results = [json.loads(line) for line in out.stdout.splitlines()]
    for r in results:
        if r["result"] != "ok":
            sys.exit(f"steady-otg: {r['id']}: {r['result']}: {r.get('message')}")
    return results


def inside_limits(v, a, v_max, a_max, j_max):
    """The state from which the limits can be held (as verify_otg.py and the brake see it)."""
    tol = 1e-9
    if abs(a) > a_max + tol:
        return False
    peak = v + a * abs(a) / (2 * j_max)
    return abs(peak) <= v_max + tol and abs(v) <= v_max + tol


# --- 1. a profile with its brake ----------------------------------------------------------------
def figure_profile(steady_otg):
    problem = {"id": "profile", "current_position": [0.0], "current_velocity": [2.6],
               "current_acceleration": [0.8], "target_position": [1.5], "target_velocity": [0.5],
               "target_acceleration": [0.0], "max_velocity": [2.0], "max_acceleration": [1.5],
               "max_jerk": [2.0]}
    (result,) = batch(steady_otg, [problem])
    segments = [tuple(s) for s in result["dofs"][0]["segments"]]
    v_max, a_max, j_max = 2.0, 1.5, 2.0
    # The brake: the segments until the state can hold the limits.
    p, v, a = 0.0, 2.6, 0.8
    t_brake = 0.0
    for dt, jerk in segments:
        if inside_limits(v, a, v_max, a_max, j_max):
            break
        p, v, a = integrate(p, v, a, jerk, dt)
        t_brake += dt
    ts, ps, vs, accs, js = sample((0.0, 2.6, 0.8), segments)
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(8, 8.5), constrained_layout=True)
    rows = [(js, "jerk [m/s³]", j_max), (accs, "acceleration [m/s²]", a_max),
            (vs, "velocity [m/s]", v_max), (ps, "position [m]", None)]
    for ax, (ys, label, bound) in zip(axes, rows):
        ax.plot(ts, ys, color="C0", linewidth=1.6)
        if bound is not None:
            for b in (bound, -bound):
                ax.axhline(b, color="0.5", linestyle="--", linewidth=0.8)
        ax.axvspan(0, t_brake, color="C3", alpha=0.12)
        t = 0.0
        for dt, _ in segments:
            t += dt
            ax.axvline(t, color="0.8", linewidth=0.6)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.25)
    axes[3].axhline(1.5, color="C2", linestyle=":", linewidth=1.2, label="target position")
    axes[2].axhline(0.5, color="C2", linestyle=":", linewidth=1.2, label="target velocity")
    axes[2].legend(loc="upper right", fontsize="small")
    axes[3].legend(loc="lower right", fontsize="small")
    axes[0].text(t_brake / 2, j_max * 0.55, "brake", color="C3", ha="center")
    axes[0].set_title("One DOF from outside its limits (v0 = 2.6 > v_max = 2): brake, then the "
                      "time-optimal profile", fontsize="medium")
    axes[3].set_xlabel(f"time [s]   (duration {result['duration']:.4f} s, "
                       f"{len(segments)} segments; dashed: limits)")
    fig.savefig(os.path.join(OUT, "otg_profile.png"), dpi=100)
    plt.close(fig)


# --- 2. the feasible-duration view ---------------------------------------------------------------
def velocity_change(v, a, vt, at, J, A):
    """Time-optimal segments from (v, a) to (vt, at) with |jerk| <= J, |a| <= A."""
    dt = abs(at - a) / J
    jr = J if at > a else -J
    v_ref = v + a * dt + jr * dt * dt / 2
    if abs(vt - v_ref) < 1e-15:
        return [(dt, jr)]
    if vt < v_ref:  # mirror image
        return [(t, -j) for t, j in velocity_change(-v, -a, -vt, -at, J, A)]
    ap = math.sqrt(J * (vt - v) + (a * a + at * at) / 2)
    if ap <= A:
        return [((ap - a) / J, J), ((ap - at) / J, -J)]
    t1, t3 = (A - a) / J, (A - at) / J
    t2 = (vt - v - (A * A - a * a) / (2 * J) - (A * A - at * at) / (2 * J)) / A
    return [(t1, J), (t2, 0.0), (t3, -J)]


def final_position(state, segments):
    p, v, a = state
    for dt, j in segments:
        p, v, a = integrate(p, v, a, j, dt)
    return p


def extremal(T, upper, v0, v_bound, J, A):
    """Extremal profile of duration T for v0 = vf, a0 = af = 0: change the velocity to a peak
    (upper) or trough (lower) and back, cruising at the velocity bound when it is reached."""
    def halves(vp):
        return velocity_change(v0, 0.0, vp, 0.0, J, A), velocity_change(vp, 0.0, v0, 0.0, J, A)

    def duration(vp):
        return sum(dt for half in halves(vp) for dt, _ in half)

    if duration(v_bound) <= T:
        up, down = halves(v_bound)
        return up + [(T - duration(v_bound), 0.0)] + down
    lo, hi = (v0, v_bound) if upper else (v_bound, v0)
    for _ in range(200):
        mid = (lo + hi) / 2
        if (duration(mid) < T) == upper:
            lo = mid
        else:
            hi = mid
    up, down = halves((lo + hi) / 2)
    return up + down


def figure_feasible_durations(steady_otg):
    v0, pf, v_max, a_max, j_max = 1.0, 1.5, 2.0, 1.0, 1.0
    Ts = [i * 0.01 for i in range(1, 801)]
    hi = [final_position((0, v0, 0), extremal(T, True, v0, v_max, j_max, a_max)) for T in Ts]
    lo = [final_position((0, v0, 0), extremal(T, False, v0, -v_max, j_max, a_max)) for T in Ts]
    feasible = [l <= pf <= h for l, h in zip(lo, hi)]
    edges = [Ts[i] for i in range(1, len(Ts)) if feasible[i] != feasible[i - 1]]
    (result,) = batch(steady_otg, [{"id": "blocked", "current_position": [0.0],
                                    "current_velocity": [v0], "target_position": [pf],
                                    "target_velocity": [v0], "max_velocity": [v_max],
                                    "max_acceleration": [a_max], "max_jerk": [j_max]}])
    t_min = result["duration"]

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(12, 4.8), constrained_layout=True,
                                  gridspec_kw={"width_ratios": [1.3, 1]})
    ax.fill_between(Ts, lo, hi, color="C0", alpha=0.18, label="reachable at T: [P_lo(T), P_hi(T)]")
    ax.plot(Ts, hi, color="C0", linewidth=1.4, label="P_hi(T): upper extremal (UDDU)")
    ax.plot(Ts, lo, color="C1", linewidth=1.4, label="P_lo(T): lower extremal (DUUD)")
    ax.axhline(pf, color="C2", linestyle="--", linewidth=1.2, label=f"target position pf = {pf:g}")
    ax.plot([T if f else math.nan for T, f in zip(Ts, feasible)], [pf] * len(Ts), color="C2",
            linewidth=5, solid_capstyle="butt", label="feasible durations")
    if len(edges) >= 3:
        ax.axvspan(edges[1], edges[2], color="C3", alpha=0.12, label="blocked interval")
    ax.axvline(t_min, color="k", linewidth=0.9, linestyle=":",
               label=f"steady-otg minimum duration {t_min:.4f} s")
    ax.set_xlim(0, Ts[-1])
    ax.set_ylim(-2, 10)
    ax.set_xlabel("duration T [s]")
    ax.set_ylabel("final position [m]")
    ax.set_title(f"p0 = 0, v0 = vf = {v0:g} m/s, a0 = af = 0; v_max 2, a_max 1, j_max 1",
                 fontsize="medium")
    ax.legend(loc="upper left", fontsize="small")
    ax.grid(True, alpha=0.25)

    # Step 2 at a feasible T: the blend of the two extremal profiles' jerk signals.
    T = 6.5
    up = extremal(T, True, v0, v_max, j_max, a_max)
    down = extremal(T, False, v0, -v_max, j_max, a_max)
    p_hi, p_lo = final_position((0, v0, 0), up), final_position((0, v0, 0), down)
    lam = (pf - p_lo) / (p_hi - p_lo)
    t_u, _, v_u, _, _ = sample((0, v0, 0), up, t_end=T)
    t_d, _, v_d, _, _ = sample((0, v0, 0), down, t_end=T)
    v_b = [lam * a + (1 - lam) * b for a, b in zip(v_u, v_d)]  # same time grid
    ax2.plot(t_u, v_u, color="C0", label=f"upper: ends at P_hi = {p_hi:.2f}")
    ax2.plot(t_d, v_d, color="C1", label=f"lower: ends at P_lo = {p_lo:.2f}")
    ax2.plot(t_u, v_b, color="C2", linewidth=2, label=f"blend, λ = {lam:.3f}: ends at pf = {pf:g}")
    for b in (v_max, -v_max):
        ax2.axhline(b, color="0.5", linestyle="--", linewidth=0.8)
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel("velocity [m/s]")
    ax2.set_title(f"Step 2 at T = {T:g} s: λ·upper + (1 − λ)·lower", fontsize="medium")
    ax2.legend(loc="lower left", fontsize="small")
    ax2.grid(True, alpha=0.25)
    fig.savefig(os.path.join(OUT, "otg_feasible_durations.png"), dpi=100)
    plt.close(fig)
    return edges, t_min


# --- 3. synchronization ---------------------------------------------------------------------------
def figure_synchronization(steady_otg):
    base = {"current_position": [0.0, 0.5, -1.0], "current_velocity": [0.4, 0.0, -0.6],
            "current_acceleration": [0.0, 0.5, 0.0], "target_position": [2.0, -0.5, 0.2],
            "target_velocity": [0.0, 0.0, 0.0], "max_velocity": [1.0, 1.0, 1.5],
            "max_acceleration": [2.0, 1.0, 2.0], "max_jerk": [4.0, 3.0, 6.0]}
    runs = batch(steady_otg, [dict(base, id="none", synchronization="none"),
                              dict(base, id="time", synchronization="time")])
    fig, axes = plt.subplots(1, 2, sharey=True, figsize=(11, 4), constrained_layout=True)
    t_end = max(r["duration"] for r in runs) * 1.05
    for ax, r in zip(axes, runs):
        for k, dof in enumerate(r["dofs"]):
            state = (base["current_position"][k], base["current_velocity"][k],
                     base["current_acceleration"][k])
            ts, _, vs, _, _ = sample(state, [tuple(s) for s in dof["segments"]], t_end=t_end)
            ax.plot(ts, vs, color=f"C{k}", label=f"DOF {k}: {dof['duration']:.3f} s")
            ax.axvline(dof["duration"], color=f"C{k}", linestyle=":", linewidth=0.9)
        ax.set_title(f"synchronization \"{r['id']}\"", fontsize="medium")
        ax.set_xlabel("time [s]")
        ax.legend(loc="upper right", fontsize="small")
        ax.grid(True, alpha=0.25)
    axes[0].set_ylabel("velocity [m/s]")
    fig.savefig(os.path.join(OUT, "otg_synchronization.png"), dpi=100)
    plt.close(fig)


def sample_stepped(state, segments, t_end, af, n=2000):
    """Samples (t, p, v, a) of segments that may set a (and v) at their start (the contract's
    3- and 4-element segments); after the last one the motion goes on with zero jerk at the
    target acceleration af (the free step at the end)."""
    ts, ps, vs, accs = [], [], [], []
    for i in range(n + 1):
        t = t_end * i / n
        p, v, a = state
        rest = t
        for seg in segments:
            if len(seg) >= 3:
                a = seg[2]
            if len(seg) >= 4:
                v = seg[3]
            if rest <= seg[0]:
                p, v, a = integrate(p, v, a, seg[1], rest)
                rest = None
                break
            p, v, a = integrate(p, v, a, seg[1], seg[0])
            rest -= seg[0]
        if rest is not None:
            p, v, a = integrate(p, v, af, 0.0, rest)
        ts.append(t), ps.append(p), vs.append(v), accs.append(a)
    return ts, ps, vs, accs


def figure_second_order(steady_otg):
    base = {"current_position": [0.0], "current_velocity": [5.0], "current_acceleration": [0.0],
            "target_position": [24.0], "target_velocity": [5.0], "target_acceleration": [0.0],
            "max_velocity": [10.0], "max_acceleration": [1.0], "max_jerk": ["inf"]}
    runs = batch(steady_otg, [dict(base, id="minimum"), dict(base, id="8 s", minimum_duration=8.0),
                              dict(base, id="at least 10 s", minimum_duration=10.0)])
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 7), constrained_layout=True)
    t_end = 13.0
    for k, r in enumerate(runs):
        segs = r["dofs"][0]["segments"]
        ts, ps, vs, accs = sample_stepped((0.0, 5.0, 0.0), segs, t_end, 0.0)
        label = f"{r['id']}: T = {r['duration']:.3g} s"
        axes[0].plot(ts, accs, color=f"C{k}", label=label)
        axes[1].plot(ts, vs, color=f"C{k}")
        axes[2].plot(ts, ps, color=f"C{k}")
        for ax in axes:
            ax.axvline(r["duration"], color=f"C{k}", linestyle=":", linewidth=0.9)
    axes[0].set_ylabel("acceleration [m/s²]")
    axes[1].set_ylabel("velocity [m/s]")
    axes[2].set_ylabel("position [m]")
    axes[2].set_xlabel("time [s]")
    axes[0].legend(loc="upper right", fontsize="small")
    axes[0].set_title("unbounded jerk: v0 = vf = 5, dp = 24, |a| ≤ 1; (8 s, 12 s) is blocked",
                      fontsize="medium")
    for ax in axes:
        ax.grid(True, alpha=0.25)
    fig.savefig(os.path.join(OUT, "otg_second_order.png"), dpi=100)
    plt.close(fig)

# --- 4. position limits ----------------------------------------------------------------------------
def figure_position_limits(steady_otg):
    base = {"current_position": [6.350514274869294], "current_velocity": [-1.093459527859975],
            "current_acceleration": [0.4241074323825753], "target_position": [6.100614512493052],
            "target_velocity": [0.0], "target_acceleration": [1.9607026905872236],
            "max_velocity": [14.549453937048472], "max_acceleration": [8.434525974514514],
            "max_jerk": [14.86760761312834]}
    p_min, p_max = 6.0998252947205645, 6.896833944407762
    runs = batch(steady_otg, [dict(base, id="without position limits"),
                              dict(base, id="with position limits", min_position=[p_min],
                                   max_position=[p_max])])
    # The velocity interface: to v 0.5 from rest (a 1, j 1), max_position 2; without the limit
    # it goes on at 0.5 after its end (dotted) and passes 2 at 4.7 s, with it it stops at 2.
    vel = {"interface": "velocity", "current_position": [0.0], "current_velocity": [0.0],
           "current_acceleration": [0.0], "target_velocity": [0.5], "target_acceleration": [0.0],
           "max_acceleration": [1.0], "max_jerk": [1.0]}
    vruns = batch(steady_otg, [dict(vel, id="velocity interface, no limit"),
                               dict(vel, id="velocity interface, max_position 2",
                                    max_position=[2.0])])
    fig, axes = plt.subplots(4, 2, figsize=(11, 10), constrained_layout=True,
                             gridspec_kw={"height_ratios": [3, 2, 2, 3]})
    state = (base["current_position"][0], base["current_velocity"][0], base["current_acceleration"][0])
    t_max = max(r["duration"] for r in runs)
    for col, r in enumerate(runs):
        ts, ps, vs, _, _ = sample(state, [tuple(s) for s in r["dofs"][0]["segments"]], n=4000)
        ax, axz, axv = axes[0][col], axes[1][col], axes[2][col]
        for a_ in (ax, axz):
            a_.plot(ts, ps, color="C0")
            a_.axhspan(p_min - 1.0, p_min, color="C3", alpha=0.12, linewidth=0)
            for limit in (p_min, p_max):
                a_.axhline(limit, color="C3", linestyle="--", linewidth=1.0)
            a_.plot([r["duration"]], [base["target_position"][0]], "ko", markersize=4)
        ax.set_ylim(p_min - 0.05, p_max + 0.05)
        axz.set_ylim(p_min - 0.01, p_min + 0.03)
        low = min(ps) - p_min
        ax.set_title(f"{r['id']}: {r['duration']:.4f} s\n"
                     f"lowest position {low:+.1e} m from min_position", fontsize="medium")
        axz.set_ylabel("zoom at min_position" if col == 0 else "")
        axv.plot(ts, vs, color="C1")
        axv.axhline(0.0, color="0.6", linewidth=0.8)
        for a_ in (ax, axz, axv):
            a_.set_xlim(0.0, t_max * 1.02)
            a_.axvline(r["duration"], color="0.4", linestyle=":", linewidth=0.9)
            a_.grid(True, alpha=0.25)
        axv.set_xlabel("time [s]")
    axes[0][0].set_ylabel("position [m]\n(dashed: limits; shaded: outside)")
    axes[2][0].set_ylabel("velocity [m/s]")
    t_show = 7.0
    for col, r in enumerate(vruns):
        ax = axes[3][col]
        segs = [tuple(x) for x in r["dofs"][0]["segments"]]
        ts, ps, vs, _, _ = sample((0.0, 0.0, 0.0), segs, n=400, t_end=t_show)
        inside = [t <= r["duration"] for t in ts]
        ax.plot([t for t, i in zip(ts, inside) if i], [p for p, i in zip(ps, inside) if i],
                color="C0", label="position")
        ax.plot([t for t, i in zip(ts, inside) if not i], [p for p, i in zip(ps, inside) if not i],
                color="C0", linestyle=":", label="after its end (zero jerk)")
        ax.plot(ts, vs, color="C1", label="velocity")
        ax.axhline(2.0, color="C3", linestyle="--", linewidth=1.0)
        ax.axhspan(2.0, 4.0, color="C3", alpha=0.12, linewidth=0)
        ax.axvline(r["duration"], color="0.4", linestyle=":", linewidth=0.9)
        ax.set_ylim(-0.1, 3.6)
        ax.set_xlim(0.0, t_show)
        ax.grid(True, alpha=0.25)
        ax.set_title(f"{r['id']}: ends at {r['duration']:.3f} s", fontsize="medium")
        ax.set_xlabel("time [s]")
    axes[3][0].set_ylabel("position [m], velocity [m/s]\n(dashed: max_position 2)")
    axes[3][0].legend(loc="upper left", fontsize="small")
    fig.savefig(os.path.join(OUT, "otg_position_limits.png"), dpi=100)
    plt.close(fig)
    return [r["duration"] for r in runs] + [r["duration"] for r in vruns]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    steady_otg = sys.argv[1]
    os.makedirs(OUT, exist_ok=True)
    figure_profile(steady_otg)
    edges, t_min = figure_feasible_durations(steady_otg)
    figure_synchronization(steady_otg)
    figure_second_order(steady_otg)
    limited = figure_position_limits(steady_otg)
    print(f"position limits example: {limited[0]} s without, {limited[1]} s with the limits; "
          f"velocity interface: {limited[2]} s without, {limited[3]} s with max_position 2")
    print(f"feasible-set edges of the example (0.01 s grid): {edges}; steady-otg minimum {t_min}")
    print(f"wrote {OUT}/otg_profile.png, otg_feasible_durations.png, otg_synchronization.png, "
          "otg_second_order.png, otg_position_limits.png")


if __name__ == "__main__":
    main()
